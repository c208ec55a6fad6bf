// `limbmpc trial` with README's follow_contacts controller registered (the
// C++ reference for tests/python/test_controllers.py): runs CONFIG (with
// each following "key=value" as --set) and writes the trial's folder to OUT
// the way `limbmpc trial` does.
//   follow_contacts_trial CONFIG OUT [key=value ...]
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "experiment/config/config.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {
std::unique_ptr<LimbController> make_follow_contacts(const ControllerContext& context);  // follow_contacts_controller.cpp
std::vector<schema::Key> follow_contacts_options();
}  // namespace limbmpc::mpc

int main(int argc, char** argv) {
  using namespace limbmpc;
  if (argc < 3) {
    std::cerr << "usage: follow_contacts_trial CONFIG OUT [key=value ...]\n";
    return 2;
  }
  mpc::register_controller("follow_contacts", "each paddle follows J dq_des, at most step_limit a step",
                           mpc::make_follow_contacts, mpc::follow_contacts_options());
  const std::vector<std::string> set(argv + 3, argv + argc);
  const experiment::Config config = experiment::load_layered_config(argv[1], {}, set);
  const sim::Scene scene = experiment::load_scene(config);
  const auto t0 = std::chrono::steady_clock::now();
  const experiment::TrialResult result = experiment::run_trial(scene, config);
  // run_trial's wall time alone, as Python's TrialResult.wall_seconds (bench/bench_python.py).
  std::cout << "wall_seconds=" << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << "\n";
  experiment::write_trial_folder(argv[2], config, result);
  return result.metrics.success ? 0 : 1;
}
