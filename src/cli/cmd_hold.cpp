// limbmpc hold: the paddles placed under the leg at a pose, then physics
// alone (no MPC) for a while; prints how still the leg and trunk stayed and
// the forces against the quasistatic prediction, as JSON.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "experiment/config/scene_source.hpp"
#include "common/json.hpp"
#include "experiment/protocol/hold.hpp"

namespace limbmpc::cli {
namespace {

struct HoldCommandOptions {
  std::string config;
  std::vector<std::string> set;
  std::vector<double> q;  // empty: the config's protocol.start
  experiment::HoldOptions hold;
};

int run_hold(HoldCommandOptions& opt) {
  const experiment::Config config = opt.config.empty() ? experiment::parse_config("", "<defaults>", opt.set)
                                                       : experiment::load_config(opt.config, opt.set);
  const std::vector<double> q = opt.q.empty() ? config.protocol.start : opt.q;
  const sim::LimbDescription& limb = experiment::limb_description(config);
  if (static_cast<int>(q.size()) != limb.link_count())
    throw std::invalid_argument("--q needs " + std::to_string(limb.link_count()) + " angles, one per link (" +
                                limb.link_list() + ")");
  opt.hold.q = q;
  const sim::Scene scene = experiment::load_scene(config);
  const experiment::HoldResult r = experiment::hold_pose(scene, config, opt.hold);
  Json j;
  j["q"] = Json::array();
  for (const double v : opt.hold.q) j["q"].push_back(json_number(v));
  j["settle_seconds"] = json_number(opt.hold.settle);
  j["seconds"] = json_number(opt.hold.seconds);
  j["steps"] = r.steps;
  j["noslip_iterations"] = r.noslip_iterations;
  j["worst_angle_error"] = json_number(r.worst_angle_error);
  j["final_angle_error"] = json_number(r.final_angle_error);
  j["max_trunk_displacement"] = json_number(r.max_trunk_displacement);
  j["final_trunk_displacement"] = json_number(r.final_trunk_displacement);
  j["paddles"] = Json::array();
  for (std::size_t i = 0; i < r.measured_force.size(); ++i) {
    const double measured = r.measured_force[i].norm(), predicted = r.predicted_force[i].norm();
    j["paddles"].push_back({{"measured_force", json_matrix(r.measured_force[i])},
                            {"predicted_force", json_matrix(r.predicted_force[i])},
                            {"relative_error", json_number(measured / predicted - 1.0)},
                            {"contacts", r.leg_contacts[i]}});
  }
  j["contacts"] = r.contacts;
  j["physics_us_per_step"] = json_number(r.physics_us_per_step);
  j["fault"] = r.fault;
  std::cout << json_text(j);
  return r.fault.empty() ? kExitOk : kExitFailure;
}

}  // namespace

Command add_hold_command(CLI::App& app) {
  auto opt = std::make_shared<HoldCommandOptions>();
  CLI::App* sub = app.add_subcommand("hold", "Hold the leg at a pose on the placed paddles (physics only, no MPC); "
                                             "print how still it stays, as JSON");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's setup)")->check(CLI::ExistingFile);
  sub->add_option("--set", opt->set, "Override a config key, e.g. --set scene.noslip_iterations=0");
  sub->add_option("--q", opt->q, "Link angles from horizontal, rad, one per link of the config's limb (thigh,shank for the leg; default: protocol.start, the paper's 0.2,-0.1)")->delimiter(',');
  sub->add_option("--settle", opt->hold.settle, "Seconds before measuring starts (default 1)")->check(CLI::Range(0.0, 600.0));
  sub->add_option("--seconds", opt->hold.seconds, "Seconds measured (default 60)")->check(CLI::Range(0.001, 3600.0));
  sub->footer("Exit status: 0 held, 1 MuJoCo raised a warning (the JSON says which), 2 bad input.");
  return {sub, [opt] { return run_hold(*opt); }};
}

}  // namespace limbmpc::cli
