// Plans the query of any scene file (docs/scene-format.md): a URDF robot (docs/robots.md) or the
// TX90 + SAH, with the region PRM and the PCA strategy or a baseline:
//
//   pcaprm_plan --scene data/examples/panda-table-pick.json --seed 1 --smooth 100
//               --out path.json --viewer-out view.json   (one line)
//   pcaprm_plan --task t-object                          (a shipped TX90 + SAH task)
//
// Prints a summary, then as the last line one JSON object with the run's numbers. Every returned
// path is checked on a fresh FCL checker after shortcutting (every waypoint, every self pair,
// every segment certified free as a whole: collision/certified_motion.hpp; with --set
// verification=sampled, at the strict resolution): "verified" and "certified" in the JSON line
// and the path file. Exit code: 0 solved and verified, 1 not solved (or not verified), 2 bad
// arguments or input.
//
//   pcaprm_plan --scene S --verify PATH_FILE     checks a path (ours, or a plain list of
//                                                configurations: apps/path_file.hpp) and exits
//                                                0 only when it is certified, 1 when not
//
// The program is apps/program.hpp over the robot packages of apps/packages.hpp; tx90_sah_grasp
// is the same program with --task t-object as its default.
#include <pcaprm/apps/packages.hpp>
#include <pcaprm/apps/program.hpp>

int main(int argc, char** argv) {
    return pcaprm::apps::plan_program<PCAPRM_ROBOT_PACKAGES>(
        argc, argv,
        {"Plan the query of a scene file (a URDF robot or the TX90 + SAH) with the region PRM "
         "and the adaptive PCA-based sampling of Rosell et al. 2013, or a baseline.",
         ""});
}
