// limbmpc model: the quasistatic model and its linearisation at one
// configuration, as JSON.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "common/json_writer.hpp"
#include "experiment/config.hpp"
#include "limb/equilibrium.hpp"
#include "limb/linearisation.hpp"

namespace limbmpc::cli {
namespace {

struct ModelOptions {
  std::string config;
  std::vector<double> q;
  bool world = false;
  bool geometric = false;
};

void write_params(json::Writer& w, const limb::LimbParams& p) {
  w.key("parameters").begin_object();
  w.key("gravity").value(p.gravity);
  w.key("gravity_form").value(limb::to_string(p.gravity_form));
  w.key("links").begin_array();
  for (const auto& l : p.links) {
    w.begin_object();
    w.key("name").value(l.name);
    w.key("length").value(l.length);
    w.key("mass").value(l.mass);
    w.key("com_fraction").value(l.com_fraction);
    w.key("radius").value(l.radius);
    w.end_object();
  }
  w.end_array();
  w.key("contacts").begin_array();
  for (const auto& c : p.contacts) {
    w.begin_object();
    w.key("link").value(p.links[c.link].name);
    w.key("distance").value(c.distance);
    w.key("stiffness").value(c.stiffness);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

// Stacked (nd) contact quantities print as one [x, y] pair per contact.
template <class V>
void write_per_contact(json::Writer& w, const char* key, const V& v) {
  w.key(key).value(Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(
      v.data(), v.size() / 2, 2));
}

int run_model(const ModelOptions& opt) {
  const experiment::Config config =
      opt.config.empty() ? experiment::Config{} : experiment::load_config(opt.config);
  const limb::LimbModel model(opt.world ? experiment::world_limb(config)
                                        : experiment::controller_limb(config));
  if (static_cast<int>(opt.q.size()) != model.joints())
    throw std::invalid_argument("--q needs " + std::to_string(model.joints()) +
                                " angles (one per link), got " + std::to_string(opt.q.size()));
  const limb::JointVector q = Eigen::Map<const Eigen::VectorXd>(opt.q.data(), opt.q.size());

  limb::LinearisationOptions lin_options;
  lin_options.include_geometric_stiffness = opt.geometric;
  // The geometric term needs a force: use the one that balances gravity with
  // the smallest norm (what the paddles would hold at this pose).
  const limb::ContactJacobian jac = model.contact_jacobian(q);
  const limb::ContactVector f_hold = limb::minimum_norm_holding_force(model, q);
  const limb::Linearisation lin = limb::linearise(model, q, lin_options, &f_hold);

  std::ostringstream text;
  json::Writer w(text);
  w.begin_object();
  w.key("q").value(q);
  w.key("g").value(model.gravity(q));
  w.key("dg_dq").value(model.gravity_jacobian(q));
  w.key("h").value(model.passive(q));
  write_per_contact(w, "x", model.contact_points(q));
  write_per_contact(w, "normals", model.contact_normals(q));
  write_per_contact(w, "tangents", model.contact_tangents(q));
  w.key("J").value(jac);
  w.key("dq_dxeq").value(lin.dq_dxeq);
  w.key("df_dxeq").value(lin.df_dxeq);
  w.key("condition_number").value(lin.condition_number);
  w.key("geometric_stiffness").value(opt.geometric);
  w.key("model").value(opt.world ? "world" : "controller");
  write_params(w, model.params());
  w.end_object();
  w.finish();
  std::cout << text.str();
  return kExitOk;
}

}  // namespace

Command add_model_command(CLI::App& app) {
  auto opt = std::make_shared<ModelOptions>();
  CLI::App* sub = app.add_subcommand(
      "model", "Print g, J, dq/dx_eq (Eq. 17) and df/dx_eq (Eq. 19) at one configuration, as JSON");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's leg)")
      ->check(CLI::ExistingFile);
  sub->add_option("--q", opt->q, "Link angles from horizontal, rad (thigh,shank,...)")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  sub->add_flag("--world", opt->world,
                "Use the simulated leg (unscaled, energy-gradient gravity) instead of the "
                "controller's model");
  sub->add_flag("--geometric", opt->geometric,
                "Keep d(J^T)/dq * f, the term Eq. 17 drops by holding J constant");
  return {sub, [opt] { return run_model(*opt); }};
}

}  // namespace limbmpc::cli
