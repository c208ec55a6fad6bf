// adaptive_mpc: horizon_mpc (N = 1 by default: the paper's one-step MPC)
// whose model is re-estimated online at every control step by
// mpc/model_estimator.hpp (mass, length, passive-moment and paddle-stiffness
// scales; recursive least squares with excitation-gated forgetting), the
// certainty-equivalent way: each step plans with the latest estimates.
// The estimates are steps.csv columns (est_mass, est_length, est_passive,
// est_stiffness: factors on the controller's configured model; the truth is
// 1 / model.mass_scale and so on) with the number of excited directions.
//
// Options: horizon_mpc's (stages, relinearise, force_change, velocity_gain)
// and the estimator's (forgetting, excitation, prior_sd, torque_sd, force_sd).
#pragma once

#include <memory>
#include <vector>

#include "mpc/limb_controller.hpp"

namespace limbmpc::mpc {

std::unique_ptr<LimbController> make_adaptive_mpc(const ControllerContext& context);
std::vector<schema::Key> adaptive_mpc_options();

}  // namespace limbmpc::mpc
