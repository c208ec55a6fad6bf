#include "experiment/protocol/model_report.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "experiment/protocol/placement.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/equilibrium.hpp"
#include "limb/linearisation.hpp"

namespace limbmpc::experiment {
namespace {

Json params_json(const limb::LimbParams& p) {
  Json j;
  j["gravity"] = json_number(p.gravity);
  j["gravity_form"] = limb::to_string(p.gravity_form);
  j["passive"] = p.passive != nullptr;
  j["links"] = Json::array();
  for (const auto& l : p.links)
    j["links"].push_back({{"name", l.name},
                          {"length", json_number(l.length)},
                          {"mass", json_number(l.mass)},
                          {"com_fraction", json_number(l.com_fraction)},
                          {"radius", json_number(l.radius)}});
  j["contacts"] = Json::array();
  for (const auto& c : p.contacts) {
    Json contact = {{"link", p.links[c.link].name}, {"distance", json_number(c.distance)}, {"stiffness", json_matrix(c.stiffness)}};
    if (!std::isnan(c.radius)) contact["radius"] = json_number(c.radius);  // its own, not its link's
    j["contacts"].push_back(contact);
  }
  return j;
}

// Stacked (nd) contact quantities print as one [x, y] pair per contact.
template <class V>
Json per_contact(const V& v) {
  return json_matrix(Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(v.data(), v.size() / 2, 2));
}

// The leg MuJoCo simulates, read off the scene at the pose (the planar
// chain the paddles are placed with: MuJoCo's masses and centres of mass,
// shank = shin + foot, contact radii by ray casts).
limb::LimbParams simulated_leg_at(const Config& config, const std::vector<double>& q) {
  const int links = limb_description(config).link_count();
  if (static_cast<int>(q.size()) != links)
    throw std::invalid_argument("--q needs " + std::to_string(links) + " angles (one per link) with --world, got " +
                                std::to_string(q.size()));
  const sim::Scene scene = load_scene(config);
  sim::World world(scene, world_config(config));
  world.set_limb_pose(limb::joint_vector(q));
  return simulated_leg(world);
}

}  // namespace

Json model_json(const Config& config, const ModelRequest& request) {
  const limb::LimbModel model(request.world ? simulated_leg_at(config, request.q) : controller_limb(config));
  if (static_cast<int>(request.q.size()) != model.joints())
    throw std::invalid_argument("--q needs " + std::to_string(model.joints()) +
                                " angles (one per link), got " + std::to_string(request.q.size()));
  const limb::JointVector q = Eigen::Map<const Eigen::VectorXd>(request.q.data(), request.q.size());

  limb::LinearisationOptions lin_options;
  lin_options.include_geometric_stiffness = request.geometric;
  // The geometric term needs a force: use the one that balances gravity with
  // the smallest norm (what the paddles would hold at this pose).
  const limb::ContactJacobian jac = model.contact_jacobian(q);
  const limb::ContactVector f_hold = limb::minimum_norm_holding_force(model, q);
  const limb::Linearisation lin = limb::linearise(model, q, lin_options, &f_hold);

  Json j;
  j["q"] = json_matrix(q);
  j["g"] = json_matrix(model.gravity(q));
  j["dg_dq"] = json_matrix(model.gravity_jacobian(q));
  j["h"] = json_matrix(model.passive(q));
  j["dh_dq"] = json_matrix(model.passive_jacobian(q));
  j["x"] = per_contact(model.contact_points(q));
  j["normals"] = per_contact(model.contact_normals(q));
  j["tangents"] = per_contact(model.contact_tangents(q));
  j["J"] = json_matrix(jac);
  j["dq_dxeq"] = json_matrix(lin.dq_dxeq);
  j["df_dxeq"] = json_matrix(lin.df_dxeq);
  j["condition_number"] = json_number(lin.condition_number);
  j["geometric_stiffness"] = request.geometric;
  j["model"] = request.world ? "world" : "controller";
  j["parameters"] = params_json(model.params());
  return j;
}

}  // namespace limbmpc::experiment
