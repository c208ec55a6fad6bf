#include "sim/clearance.hpp"

#include "sim/mujoco_errors.hpp"

namespace limbmpc::sim {
namespace {

struct Forward {
  const mjModel* m;
  mjData* d;
};
void forward_call(void* p) {
  auto* f = static_cast<Forward*>(p);
  mj_forward(f->m, f->d);
}

}  // namespace

ClearanceProbe::ClearanceProbe(const Scene& scene, double range) : scene_(scene), range_(range) {
  install_mujoco_handlers();
  model_.reset(mj_copyModel(nullptr, scene.model()));
  data_.reset(mj_makeData(model_.get()));
  mjModel* m = model_.get();
  const SceneIds& ids = scene.ids();
  // Only leg-platform pairs, each reported within the range: a wide margin
  // on the leg's and the platform's geoms, and every other geom silenced.
  for (int g = 0; g < m->ngeom; ++g) {
    if (ids.is_limb_geom[g] || ids.is_platform_geom[g]) {
      m->geom_margin[g] = range;
    } else {
      m->geom_contype[g] = 0;
      m->geom_conaffinity[g] = 0;
    }
  }
  names_.resize(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    names_[g] = n ? n : "geom " + std::to_string(g);
  }
}

const std::string& ClearanceProbe::geom_name(int geom) const {
  static const std::string none = "none";
  return geom >= 0 && geom < static_cast<int>(names_.size()) ? names_[geom] : none;
}

Clearance ClearanceProbe::at(const limb::JointVector& q) {
  const SceneIds& ids = scene_.ids();
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  d->qpos[ids.joint_qpos[0]] = q[0];
  for (int k = 1; k < ids.link_count(); ++k) d->qpos[ids.joint_qpos[k]] = q[k] - q[k - 1];
  for (const PaddleIds& p : ids.paddles) d->qpos[p.qpos_z] = -1.0;
  Forward f{m, d};
  guarded_call(forward_call, &f);
  if (ids.distal_joint >= 0) {
    const double* range = m->jnt_range + 2 * ids.distal_joint;
    d->qpos[ids.distal_qpos] = d->qfrc_bias[m->jnt_dofadr[ids.distal_joint]] > 0.0 ? range[0] : range[1];
    guarded_call(forward_call, &f);
  }
  Clearance out{range_, -1};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int leg = ids.is_limb_geom[con.geom1] ? con.geom1 : ids.is_limb_geom[con.geom2] ? con.geom2 : -1;
    if (leg < 0 || con.dist >= out.distance) continue;
    out.distance = con.dist;
    out.leg_geom = leg;
  }
  return out;
}

}  // namespace limbmpc::sim
