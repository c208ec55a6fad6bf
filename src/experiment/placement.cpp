#include "experiment/placement.hpp"

#include <Eigen/LU>
#include <cmath>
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
  const int bodies[2] = {ids.links[0], ids.links[1]};
  const int next[2] = {ids.links[1], ids.distal};
  const std::array<std::string, 2>& names = ids.limb->link_names;
  for (int k = 0; k < 2; ++k) {
    limb::LinkParams link;
    link.name = names[k];
    link.length = m->body_pos[3 * next[k]];  // child joint along the link's x axis
    link.mass = k == 0 ? m->body_mass[bodies[k]] : m->body_subtreemass[bodies[k]];
    const double angle = sim::link_angle(d, bodies[k]);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle));
    // Thigh: its own centre of mass; shank: shin and foot together.
    const limb::Vec2 com = k == 0 ? xz(d->xipos + 3 * bodies[k]) : xz(d->subtree_com + 3 * bodies[k]);
    link.com_fraction = (com - xz(d->xpos + 3 * bodies[k])).dot(axis) / link.length;
    p.links.push_back(link);
  }
  // Radius at each paddle: cast a ray up along the inward normal from below the link.
  for (int i = 0; i < 2; ++i) {
    const int body = bodies[i];
    const double angle = sim::link_angle(d, body);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle)), normal(std::sin(angle), -std::cos(angle));
    const limb::Vec2 on_axis = xz(d->xpos + 3 * body) + config.paddle_distance[i] * axis;
    const limb::Vec2 start = on_axis + 0.5 * normal;
    const mjtNum pnt[3] = {start.x(), d->xpos[3 * body + 1], start.y()};
    const mjtNum vec[3] = {-normal.x(), 0.0, -normal.y()};
    // Against the leg's collision shapes only: the visual ones are not what
    // the paddle will touch.
    double distance = -1.0;
    for (const int g : ids.limb_geoms) {
      const double hit = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt, vec,
                                     m->geom_type[g]);
      if (hit >= 0.0 && (distance < 0.0 || hit < distance)) distance = hit;
    }
    if (distance < 0.0)
      throw std::runtime_error("paddle placement: no leg surface below link " + p.links[i].name);
    p.links[i].radius = 0.5 - distance;
    limb::ContactParams c;
    c.link = i;
    c.distance = config.paddle_distance[i];
    c.stiffness = config.gains[i].stiffness;
    p.contacts.push_back(c);
  }
  // The human's passive moments at the foot's present angle.
  if (config.passive)
    p.passive = std::make_shared<limb::PlanarLegPassive>(config.passive, world.passive().joints(d)[2],
                                                         limb::GravityForm::energy_gradient);
  limb::validate(p);
  return p;
}

Placement place_paddles(sim::World& world) {
  mjData* d = world.data();
  const sim::SceneIds& ids = world.scene().ids();
  Placement out;
  out.true_leg = simulated_leg(world);
  out.hip = world.hip_position();
  const limb::LimbModel leg(out.true_leg);
  limb::JointVector q(2);
  q << sim::link_angle(d, ids.links[0]), sim::link_angle(d, ids.links[1]);
  out.predicted_force = limb::normal_holding_force(leg, q);
  const limb::ContactVector points = leg.contact_points(q);
  const limb::ContactVector normals = leg.contact_normals(q);
  for (int i = 0; i < 2; ++i) {
    const sim::PaddleIds& p = ids.paddles[i];
    out.contact_point[i] = out.hip + points.segment<2>(2 * i);
    const limb::Vec2 centre = out.contact_point[i] + p.half_thickness * normals.segment<2>(2 * i);
    d->qpos[p.qpos_x] = centre.x() - p.origin[0];
    d->qpos[p.qpos_z] = centre.y() - p.origin[2];
    d->qpos[p.qpos_pitch] = q[i];
    const limb::Vec2 f = out.predicted_force.segment<2>(2 * i);
    world.controller().set_equilibrium(i, centre + world.config().gains[i].stiffness.partialPivLu().solve(f));
  }
  world.forward();
  return out;
}

}  // namespace limbmpc::experiment
