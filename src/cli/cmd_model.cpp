// limbmpc model: the quasistatic model and its linearisation at one
// configuration, as JSON.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "experiment/config/scene_source.hpp"
#include "common/json.hpp"
#include "experiment/config/config.hpp"
#include "experiment/protocol/model_report.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/equilibrium.hpp"
#include "limb/linearisation.hpp"

namespace limbmpc::cli {
namespace {

struct ModelOptions {
  std::string config;
  std::vector<std::string> set;
  std::vector<double> q;
  bool world = false;
  bool geometric = false;
};

int run_model(const ModelOptions& opt) {
  const experiment::Config config = opt.config.empty() ? experiment::parse_config("", "<defaults>", opt.set)
                                                       : experiment::load_config(opt.config, opt.set);
  std::cout << json_text(experiment::model_json(config, {opt.q, opt.world, opt.geometric}));
  return kExitOk;
}

}  // namespace

Command add_model_command(CLI::App& app) {
  auto opt = std::make_shared<ModelOptions>();
  CLI::App* sub = app.add_subcommand(
      "model", "Print g, J, dq/dx_eq (Eq. 17) and df/dx_eq (Eq. 19) at one configuration, as JSON");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's leg)")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", opt->set, "Override a config key, e.g. --set human.preset=female_p05");
  sub->add_option("--q", opt->q, "Link angles from horizontal, rad (thigh,shank,...)")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  sub->add_flag("--world", opt->world,
                "Use the leg MuJoCo simulates, read off the scene at --q (its masses, centres of mass "
                "and contact radii; energy-gradient gravity), instead of the controller's model");
  sub->add_flag("--geometric", opt->geometric,
                "Keep d(J^T)/dq * f, the term Eq. 17 drops by holding J constant");
  return {sub, [opt] { return run_model(*opt); }};
}

}  // namespace limbmpc::cli
