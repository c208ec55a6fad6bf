#include "sim/passive_joints.hpp"

#include <stdexcept>

namespace limbmpc::sim {

PassiveJoints::PassiveJoints(const Scene& scene, std::shared_ptr<const limb::LegPassiveModel> model)
    : model_(std::move(model)) {
  const SceneIds& ids = scene.ids();
  const mjModel* m = scene.model();
  // The leg's model acts at its three hinges (hip, knee, ankle); with no
  // model there is nothing to find.
  if (!model_) return;
  if (ids.distal_joint < 0 || ids.link_count() != 2)
    throw std::invalid_argument("passive joint moments are a model of the leg's hip, knee and ankle; the " +
                                ids.limb->name + " is not a two-link limb with a distal hinge");
  const int joints[3] = {ids.joints[0], ids.joints[1], ids.distal_joint};
  for (int k = 0; k < 3; ++k) {
    qpos_[k] = m->jnt_qposadr[joints[k]];
    dof_[k] = m->jnt_dofadr[joints[k]];
  }
}

limb::LegJoints PassiveJoints::joints(const mjData* d) const {
  return limb::LegJoints(d->qpos[qpos_[0]], d->qpos[qpos_[1]], d->qpos[qpos_[2]]);
}

limb::LegTorques PassiveJoints::torques(const mjData* d) const {
  if (!model_) return limb::LegTorques::Zero();
  return model_->torque(joints(d));
}

void PassiveJoints::apply(mjData* d) const {
  if (!model_) return;
  const limb::LegTorques tau = model_->torque(joints(d));
  for (int k = 0; k < 3; ++k) d->qfrc_applied[dof_[k]] += tau[k];
}

}  // namespace limbmpc::sim
