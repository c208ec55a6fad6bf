#include "experiment/protocol/placement.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "limb/equilibrium.hpp"
#include "limb/limb_model.hpp"
#include "limb/planar_leg_passive.hpp"

namespace limbmpc::experiment {

using sim::xz;

limb::LimbParams simulated_leg(sim::World& world) {
  world.forward();
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const sim::SceneIds& ids = world.scene().ids();
  const sim::WorldConfig& config = world.config();
  limb::LimbParams p;
  p.gravity = config.gravity;
  p.gravity_form = limb::GravityForm::energy_gradient;
  const int n_links = ids.link_count();
  const std::vector<std::string> names = ids.limb->link_names();
  for (int k = 0; k < n_links; ++k) {
    const int body = ids.links[k];
    const bool last = k + 1 == n_links;
    const int next = last ? ids.distal : ids.links[k + 1];
    limb::LinkParams link;
    link.name = names[k];
    // The child joint along the link's x axis; a last link without a
    // distal body ends where its limb file says.
    link.length = next >= 0 ? m->body_pos[3 * next] : config.last_link_length;
    // The last link carries the distal body (the foot into the shank).
    link.mass = last ? m->body_subtreemass[body] : m->body_mass[body];
    const double angle = sim::link_angle(d, body);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle));
    const limb::Vec2 com = last ? xz(d->subtree_com + 3 * body) : xz(d->xipos + 3 * body);
    link.com_fraction = (com - xz(d->xpos + 3 * body)).dot(axis) / link.length;
    p.links.push_back(link);
  }
  // Radius at each paddle: cast a ray up along the inward normal from below the link.
  for (int i = 0; i < ids.paddle_count(); ++i) {
    const int link = config.paddle_link[i];
    const int body = ids.links[link];
    const double angle = sim::link_angle(d, body);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle)), normal(std::sin(angle), -std::cos(angle));
    const limb::Vec2 on_axis = xz(d->xpos + 3 * body) + config.paddle_distance[i] * axis;
    const limb::Vec2 start = on_axis + 0.5 * normal;
    const mjtNum pnt[3] = {start.x(), d->xpos[3 * body + 1], start.y()};
    const mjtNum vec[3] = {-normal.x(), 0.0, -normal.y()};
    // Against the limb's collision shapes only: the visual ones are not what
    // the paddle will touch.
    double distance = -1.0;
    for (const int g : ids.limb_geoms) {
      const double hit = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt, vec,
                                     m->geom_type[g]);
      if (hit >= 0.0 && (distance < 0.0 || hit < distance)) distance = hit;
    }
    if (distance < 0.0)
      throw std::runtime_error("paddle placement: no " + ids.limb->noun + " surface below link " +
                               p.links[link].name + " at " + std::to_string(config.paddle_distance[i]) + " m");
    limb::ContactParams c;
    c.link = link;
    c.distance = config.paddle_distance[i];
    c.stiffness = config.gains[i].stiffness;
    // On tissue the paddle acts through it: the two in series (the tissue's
    // taken isotropic, as the controller's model takes it).
    if (ids.paddles[i].tissue_joint >= 0)
      c.stiffness = (c.stiffness.inverse() +
                     limb::Mat2::Identity() / m->jnt_stiffness[ids.paddles[i].tissue_joint]).inverse();
    c.radius = 0.5 - distance;
    p.contacts.push_back(c);
  }
  // The link's radius: that of its first paddle (a link without one keeps 0,
  // which nothing reads).
  for (int i = ids.paddle_count() - 1; i >= 0; --i) p.links[p.contacts[i].link].radius = p.contacts[i].radius;
  // A paddle beyond the last link's joint-to-joint length presses on the
  // distal body the link carries rigidly (a welded foot's heel).
  for (const auto& c : p.contacts)
    if (c.link + 1 == n_links) p.links[c.link].reach = std::max(p.links[c.link].reach, c.distance);
  // A contact whose radius is its link's says so (NaN), as the config's do.
  for (auto& c : p.contacts)
    if (c.radius == p.links[c.link].radius) c.radius = std::numeric_limits<double>::quiet_NaN();
  // The human's passive moments at the foot's present angle.
  if (config.passive)
    p.passive = std::make_shared<limb::PlanarLegPassive>(config.passive, world.passive().joints(d)[2],
                                                         limb::GravityForm::energy_gradient);
  limb::validate(p);
  return p;
}

Placement place_paddles(sim::World& world, double min_push) {
  mjData* d = world.data();
  const sim::SceneIds& ids = world.scene().ids();
  Placement out;
  out.true_leg = simulated_leg(world);
  out.hip = world.hip_position();
  const limb::LimbModel leg(out.true_leg);
  limb::JointVector q(ids.link_count());
  for (int k = 0; k < ids.link_count(); ++k) q[k] = sim::link_angle(d, ids.links[k]);
  out.predicted_force = limb::normal_holding_force(leg, q, min_push);
  const limb::ContactVector points = leg.contact_points(q);
  const limb::ContactVector normals = leg.contact_normals(q);
  for (int i = 0; i < ids.paddle_count(); ++i) {
    const sim::PaddleIds& p = ids.paddles[i];
    out.contact_point.push_back(out.hip + points.segment<2>(2 * i));
    const limb::Vec2 n = normals.segment<2>(2 * i);
    const limb::Vec2 f = out.predicted_force.segment<2>(2 * i);
    // On tissue the face sinks toward the paddle by the normal force over
    // the tissue's stiffness: the paddle starts that much nearer the limb,
    // so that the face meets it where a rigid paddle would.
    const limb::Vec2 face = out.contact_point[i] + p.half_thickness * n;
    limb::Vec2 centre = face;
    if (p.tissue_joint >= 0) {
      const double k = world.model()->jnt_stiffness[p.tissue_joint];
      const double pressed = std::max(0.0, -f.dot(n)) / k;
      centre = face - pressed * n;
      d->qpos[p.qpos_tissue] = -pressed;
    }
    d->qpos[p.qpos_x] = centre.x() - p.origin[0];
    d->qpos[p.qpos_z] = centre.y() - p.origin[2];
    d->qpos[p.qpos_pitch] = q[out.true_leg.contacts[i].link];
    world.controller().set_equilibrium(i, centre + world.config().gains[i].stiffness.partialPivLu().solve(f));
  }
  world.set_pitch_targets(q);
  world.forward();
  return out;
}

}  // namespace limbmpc::experiment
