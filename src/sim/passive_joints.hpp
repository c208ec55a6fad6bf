// The simulated human's passive joint moments: a force source that adds a
// LegPassiveModel's torques at the right hip, knee and ankle to
// qfrc_applied every physics step (World clears it first). The hinges'
// coordinates are the model's (limb/leg_passive.hpp), so the torques go in
// as they are. No allocation.
#pragma once

#include <memory>

#include "limb/leg_passive.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {

class PassiveJoints {
 public:
  PassiveJoints(const Scene& scene, std::shared_ptr<const limb::LegPassiveModel> model);

  bool active() const { return model_ != nullptr; }
  // The hinges' angles (hip, knee, ankle) at d's qpos.
  limb::LegJoints joints(const mjData* d) const;
  // The torques at d's qpos (zero without a model).
  limb::LegTorques torques(const mjData* d) const;
  // Adds torques(d) to qfrc_applied.
  void apply(mjData* d) const;
  const limb::LegPassiveModel* model() const { return model_.get(); }

 private:
  std::shared_ptr<const limb::LegPassiveModel> model_;
  int qpos_[3] = {0, 0, 0};  // found only with a model
  int dof_[3] = {0, 0, 0};
};

}  // namespace limbmpc::sim
