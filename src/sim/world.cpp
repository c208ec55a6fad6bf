#include "sim/world.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "limb/equilibrium.hpp"

namespace limbmpc::sim {
namespace {

limb::Vec2 xz(const mjtNum* v) { return {v[0], v[2]}; }

}  // namespace

World::World(const Scene& scene, const WorldConfig& config)
    : scene_(scene),
      config_(config),
      model_(mj_copyModel(nullptr, scene.model())),
      data_(mj_makeData(model_.get())),
      controller_(scene, config.gains),
      sensor_(scene) {
  model_->opt.timestep = config.timestep;
  model_->opt.gravity[0] = model_->opt.gravity[1] = 0.0;
  model_->opt.gravity[2] = -config.gravity;
  controller_.configure(model_.get());
  mj_forward(model_.get(), data_.get());
}

limb::Vec2 World::hip_position() const { return xz(data_->xpos + 3 * scene_.ids().thigh); }

void World::set_leg_pose(double thigh, double shank) {
  const SceneIds& ids = scene_.ids();
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  d->qpos[ids.hip_qpos] = thigh;           // the pelvis is level at rest
  d->qpos[ids.knee_qpos] = shank - thigh;  // relative knee angle
  for (const PaddleIds& p : ids.paddles) d->qpos[p.qpos_z] = -1.0;  // out of the way
  // The foot has no stiffness: start it at the limit gravity takes it to.
  mj_forward(m, d);
  const int ankle_dof = m->jnt_dofadr[ids.ankle];
  const double* range = m->jnt_range + 2 * ids.ankle;
  d->qpos[ids.ankle_qpos] = d->qfrc_bias[ankle_dof] > 0.0 ? range[0] : range[1];
  mj_forward(m, d);
}

limb::LimbParams World::true_leg_params() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const SceneIds& ids = scene_.ids();
  mj_forward(m, d);
  limb::LimbParams p;
  p.gravity = config_.gravity;
  p.gravity_form = limb::GravityForm::energy_gradient;
  const int bodies[2] = {ids.thigh, ids.shin};
  const int next[2] = {ids.shin, ids.foot};
  const char* names[2] = {"thigh", "shank"};
  for (int k = 0; k < 2; ++k) {
    limb::LinkParams link;
    link.name = names[k];
    link.length = m->body_pos[3 * next[k]];  // child joint along the link's x axis
    link.mass = k == 0 ? m->body_mass[bodies[k]] : m->body_subtreemass[bodies[k]];
    const double angle = link_angle(d, bodies[k]);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle));
    // Thigh: its own centre of mass; shank: shin and foot together.
    const limb::Vec2 com = k == 0 ? xz(d->xipos + 3 * bodies[k]) : xz(d->subtree_com + 3 * bodies[k]);
    link.com_fraction = (com - xz(d->xpos + 3 * bodies[k])).dot(axis) / link.length;
    p.links.push_back(link);
  }
  // Radius at each paddle: cast a ray up along the inward normal from below the link.
  for (int i = 0; i < 2; ++i) {
    const int body = bodies[i];
    const double angle = link_angle(d, body);
    const limb::Vec2 axis(std::cos(angle), std::sin(angle)), normal(std::sin(angle), -std::cos(angle));
    const limb::Vec2 on_axis = xz(d->xpos + 3 * body) + config_.paddle_distance[i] * axis;
    const limb::Vec2 start = on_axis + 0.5 * normal;
    const mjtNum pnt[3] = {start.x(), d->xpos[3 * body + 1], start.y()};
    const mjtNum vec[3] = {-normal.x(), 0.0, -normal.y()};
    int geom = -1;
    // flg_static = 0: skip the platform (static); the paddles are parked below.
    const double distance = mj_ray(m, d, pnt, vec, nullptr, 0, -1, &geom);
    if (geom < 0 || !ids.is_leg_geom[geom])
      throw std::runtime_error("paddle placement: no leg surface below link " + p.links[i].name);
    p.links[i].radius = 0.5 - distance;
    limb::ContactParams c;
    c.link = i;
    c.distance = config_.paddle_distance[i];
    c.stiffness = config_.gains[i].stiffness;
    p.contacts.push_back(c);
  }
  limb::validate(p);
  return p;
}

Placement World::place_paddles() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const SceneIds& ids = scene_.ids();
  Placement out;
  out.true_leg = true_leg_params();
  out.hip = hip_position();
  const limb::LimbModel leg(out.true_leg);
  limb::JointVector q(2);
  q << link_angle(d, ids.thigh), link_angle(d, ids.shin);
  out.predicted_force = limb::normal_holding_force(leg, q);
  const limb::ContactVector points = leg.contact_points(q);
  const limb::ContactVector normals = leg.contact_normals(q);
  for (int i = 0; i < 2; ++i) {
    const PaddleIds& p = ids.paddles[i];
    out.contact_point[i] = out.hip + points.segment<2>(2 * i);
    const limb::Vec2 centre = out.contact_point[i] + p.half_thickness * normals.segment<2>(2 * i);
    d->qpos[p.qpos_x] = centre.x() - p.origin[0];
    d->qpos[p.qpos_z] = centre.y() - p.origin[2];
    d->qpos[p.qpos_pitch] = q[i];
    const limb::Vec2 f = out.predicted_force.segment<2>(2 * i);
    controller_.set_equilibrium(i, centre + config_.gains[i].stiffness.partialPivLu().solve(f));
  }
  mj_forward(m, d);
  return out;
}

void World::step(Measurement* reading) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_step1(m, d);
  if (reading != nullptr) sensor_.read(m, d, controller_, *reading);
  controller_.apply(m, d);
  mj_step2(m, d);
}

void World::measure(Measurement& out) {
  mj_forward(model_.get(), data_.get());
  sensor_.read(model_.get(), data_.get(), controller_, out);
}

void World::reset_reference() {
  mj_forward(model_.get(), data_.get());
  sensor_.set_reference(model_.get(), data_.get(), controller_);
}

}  // namespace limbmpc::sim
