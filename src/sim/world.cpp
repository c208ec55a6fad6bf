#include "sim/world.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "sim/mujoco_errors.hpp"

namespace limbmpc::sim {
namespace {

struct ModelData {
  const mjModel* m;
  mjData* d;
};

void forward_call(void* p) {
  auto* md = static_cast<ModelData*>(p);
  mj_forward(md->m, md->d);
}

// Copies the model and makes its data inside a guarded call.
struct Construction {
  const mjModel* source;
  mjModel* model = nullptr;
  mjData* data = nullptr;
};
void construct_call(void* p) {
  auto* c = static_cast<Construction*>(p);
  c->model = mj_copyModel(nullptr, c->source);
  c->data = mj_makeData(c->model);
}


}  // namespace

// Per-paddle settings a config leaves empty are the limb file's.
WorldConfig completed(const Scene& scene, WorldConfig c) {
  const LimbDescription& limb = *scene.ids().limb;
  if (c.gains.empty())
    for (const PaddleDescription& p : limb.paddles) {
      PaddleGains g;
      g.stiffness = limb::Mat2::Identity() * p.stiffness;
      g.damping = limb::Mat2::Identity() * p.damping;
      c.gains.push_back(g);
    }
  if (c.paddle_link.empty())
    for (const PaddleDescription& p : limb.paddles) c.paddle_link.push_back(limb.link_index(p.link));
  if (c.paddle_distance.empty())
    for (const PaddleDescription& p : limb.paddles) c.paddle_distance.push_back(p.distance);
  if (c.last_link_length <= 0.0) c.last_link_length = limb.links.back().scene_length;
  return c;
}

World::World(const Scene& scene, const WorldConfig& config)
    : scene_(scene),
      config_(completed(scene, config)),
      controller_(scene, config_.gains),
      passive_(scene, config_.passive),
      sensor_(scene, config_.paddle_link) {
  Construction c{scene.model()};
  guarded_call(construct_call, &c);
  model_.reset(c.model);
  data_.reset(c.data);
  if (static_cast<int>(config_.paddle_distance.size()) != scene.ids().paddle_count())
    throw std::invalid_argument("a distance is needed for each of the scene's paddles");
  model_->opt.timestep = config.timestep;
  if (config.noslip_iterations >= 0) model_->opt.noslip_iterations = config.noslip_iterations;
  model_->opt.gravity[0] = model_->opt.gravity[1] = 0.0;
  model_->opt.gravity[2] = -config.gravity;
  controller_.configure(model_.get());
  forward();
}

limb::Vec2 World::hip_position() const { return xz(data_->xpos + 3 * scene_.ids().links[0]); }

void World::forward() {
  ModelData md{model_.get(), data_.get()};
  guarded_call(forward_call, &md);
}

void World::set_limb_pose(const limb::JointVector& q) {
  const SceneIds& ids = scene_.ids();
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (q.size() != ids.link_count())
    throw std::invalid_argument("the " + ids.limb->name + " has " + std::to_string(ids.link_count()) +
                                " links; a pose of " + std::to_string(q.size()) + " angles was given");
  mj_resetData(m, d);
  fault_kind_ = -1;
  d->qpos[ids.joint_qpos[0]] = q[0];  // the base is level at rest
  for (int k = 1; k < ids.link_count(); ++k) d->qpos[ids.joint_qpos[k]] = q[k] - q[k - 1];  // relative hinges
  for (const PaddleIds& p : ids.paddles) d->qpos[p.qpos_z] = -1.0;  // out of the way
  forward();
  if (ids.distal_joint < 0) return;  // a welded distal body (the hand)
  // The foot has no stiffness: start it at the limit gravity takes it to.
  const int ankle_dof = m->jnt_dofadr[ids.distal_joint];
  const double* range = m->jnt_range + 2 * ids.distal_joint;
  if (!passive_.active()) {
    d->qpos[ids.distal_qpos] = d->qfrc_bias[ankle_dof] > 0.0 ? range[0] : range[1];
    forward();
    return;
  }
  // With passive moments: where they balance the foot's weight, or the
  // limit the two together take it to.
  auto net = [&](double ankle) {
    d->qpos[ids.distal_qpos] = ankle;
    forward();
    return passive_.torques(d)[2] - d->qfrc_bias[ankle_dof];
  };
  double lo = range[0], hi = range[1];
  const double f_lo = net(lo), f_hi = net(hi);
  if (f_lo <= 0.0 || f_hi >= 0.0) {
    d->qpos[ids.distal_qpos] = f_lo <= 0.0 ? lo : hi;
  } else {
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (net(mid) > 0.0 ? lo : hi) = mid;
    }
    d->qpos[ids.distal_qpos] = 0.5 * (lo + hi);
  }
  forward();
}

void World::physics_step(void* self) {
  World& w = *static_cast<World*>(self);
  const mjModel* m = w.model_.get();
  mjData* d = w.data_.get();
  mj_step1(m, d);
  mju_zero(d->qfrc_applied, m->nv);
  w.controller_.apply(m, d);
  w.passive_.apply(d);
  mj_step2(m, d);
}

void World::step(Measurement* reading) {
  const auto start = std::chrono::steady_clock::now();
  guarded_call(physics_step, this);
  physics_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++steps_taken_;
  check_warnings();
  if (reading != nullptr) sensor_.read(model_.get(), data_.get(), *reading);
}

void World::check_warnings() {
  if (fault_kind_ >= 0) return;
  for (int k = 0; k < mjNWARNING; ++k) {
    // Visual geoms fill up only in rendering, never in the physics.
    if (k == mjWARN_VGEOMFULL || data_->warning[k].number == 0) continue;
    fault_kind_ = k;
    fault_info_ = data_->warning[k].lastinfo;
    return;
  }
}

std::string World::fault() const {
  if (fault_kind_ < 0) return "";
  // Our own texts: mju_warningText writes a static buffer shared by threads.
  const std::string at = " (index " + std::to_string(fault_info_) + ")";
  switch (fault_kind_) {
    case mjWARN_INERTIA: return "MuJoCo warning: singular inertia matrix" + at;
    case mjWARN_CONTACTFULL: return "MuJoCo warning: contact buffer full (raise nconmax)";
    case mjWARN_CNSTRFULL: return "MuJoCo warning: constraint buffer full (raise njmax)";
    case mjWARN_BADQPOS: return "MuJoCo warning: NaN, Inf or huge value in qpos" + at + ", simulation reset";
    case mjWARN_BADQVEL: return "MuJoCo warning: NaN, Inf or huge value in qvel" + at + ", simulation reset";
    case mjWARN_BADQACC: return "MuJoCo warning: NaN, Inf or huge value in qacc" + at + ", simulation reset";
    case mjWARN_BADCTRL: return "MuJoCo warning: NaN, Inf or huge value in ctrl" + at;
    default: return "MuJoCo warning " + std::to_string(fault_kind_) + at;
  }
}

void World::measure(Measurement& out) {
  forward();
  sensor_.read(model_.get(), data_.get(), out);
}

void World::set_pitch_targets(const limb::JointVector& link_angles) {
  for (int i = 0; i < controller_.paddles(); ++i)
    controller_.set_pitch_target(i, link_angles[config_.paddle_link[i]]);
}

void World::reset_reference() {
  forward();
  sensor_.set_reference(model_.get(), data_.get());
}

}  // namespace limbmpc::sim
