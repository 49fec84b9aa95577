// Downstream use of the fcl component: the flagship's checker on the T-object task's goal.
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/apps/tx90_sah_checker.hpp>
int main() {
    const auto t = pcaprm::apps::load_task("t-object");
    auto checker = pcaprm::apps::make_tx90_sah_checker(t);
    return checker.is_valid(t.goal) && checker.is_valid(t.init) ? 0 : 1;
}
