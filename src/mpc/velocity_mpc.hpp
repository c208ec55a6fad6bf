// The paper's MPC aiming at where the leg is going, not where it is: the
// quasistatic model assumes the leg is at rest at every control instant,
// but it is still moving (it covers about a third of a step's motion in one
// period). velocity_mpc extrapolates the last period's measured motion,
//   dq_des' = dq_des - velocity_gain T (q - q_previous),   T the control period,
// and otherwise solves the paper's Fig. 2 QP unchanged. In the closed loop
// this adds proportional action on the measured motion to the paper's
// purely integral update of x_eq (study/hold_map.cpp,
// results/hold_study/README.md). Option: velocity_gain, in 1/s (default 9: the
// 3 per step it was at the paper's 3 Hz), so that a gain means the same at
// any controller.rate_hz.
#pragma once

#include <memory>
#include <vector>

#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {

std::unique_ptr<LimbController> make_velocity_mpc(const ControllerContext& context);

// The same, damping only the leg's motion relative to its target:
//   dq_des' = dq_des - velocity_gain T ((q - q_previous) - (target - target_previous)),
// so that following the waypoints is not slowed; in a hold (target fixed)
// it is velocity_mpc.
std::unique_ptr<LimbController> make_tracking_mpc(const ControllerContext& context);

// Their options (the same for both): velocity_gain.
std::vector<schema::Key> velocity_mpc_options();

}  // namespace limbmpc::mpc
