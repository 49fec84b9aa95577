// The flagship demo: plan a grasping motion for the TX90 arm + SAH hand in one of the paper's
// scenes (Rosell et al., Autonomous Robots 2013) with the adaptive PCA-based PRM or a baseline.
//
//   tx90_sah_grasp --task t-object --sampler pca --seed 1 --smooth 200 --out path.json
//
// Prints a summary, then as the last line one JSON object with the run's numbers (path_length and
// path_waypoints of the final path, after --smooth; path_length_raw before it). Every returned
// path is checked on a fresh FCL checker, whatever the profile (every waypoint, full
// self-collision, every segment certified free as a whole: collision/certified_motion.hpp; with
// --set verification=sampled, at 0.0005 control units): "verified" and "certified" in the JSON
// line and the path file. Exit code: 0 solved and verified, 1 not solved (or solved but not
// verified), 2 bad arguments.
//
//   tx90_sah_grasp --task t-object --verify PATH_FILE   checks a path (ours: "controls", or a
//                                                       plain list of 11 controls per line:
//                                                       apps/path_file.hpp); exit 0 only when
//                                                       it is certified, 1 when not
//
// It is pcaprm_plan (apps/program.hpp over apps/packages.hpp) with --task t-object as its
// default: it plans a URDF robot's scene file too.
#include <pcaprm/apps/packages.hpp>
#include <pcaprm/apps/program.hpp>

int main(int argc, char** argv) {
    return pcaprm::apps::plan_program<PCAPRM_ROBOT_PACKAGES>(
        argc, argv,
        {"Plan a grasp for the TX90 + SAH hand with the adaptive PCA-based PRM (Rosell et al. "
         "2013) or a baseline sampler; any scene file with --scene.",
         "t-object"});
}
