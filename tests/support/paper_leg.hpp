// The paper's leg as the layers below sim/ see it, for their tests and
// benchmarks. The program itself reads the leg from
// models/right_leg.limb.yaml; HumanConfig.DefaultIsThePaperRagdollAndTodaysControllerModel
// checks that this fixture is that file's leg (links, paddles, joint limits).
#pragma once

#include "limb/limb_params.hpp"
#include "mpc/controller.hpp"

namespace limbmpc::testing {

// Thigh and shank (with foot) of a 50th-percentile male, contacts 0.2 m from
// the hip and 0.198 m from the knee, K = 1000 N/m (Sec. IV-A, IV-D).
limb::LimbParams paper_leg();

// The MPC's hip and knee ranges on relative angles (Eq. 10), rad.
mpc::QpLimits paper_limits();

// MpcParams{} with the paper's joint limits: the paper's MPC on its leg.
mpc::MpcParams paper_mpc_params();

}  // namespace limbmpc::testing
