#include "support/paper_leg.hpp"

namespace limbmpc::testing {

limb::LimbParams paper_leg() {
  limb::LimbParams p;
  p.links = {
      {"thigh", 0.42672, 12.3, 0.5, 0.0618744},
      {"shank", 0.41402, 4.95, 0.5, 0.0476123},
  };
  p.contacts = {
      {0, 0.2, limb::Mat2::Identity() * 1000.0},
      {1, 0.198, limb::Mat2::Identity() * 1000.0},
  };
  p.gravity = 9.81;
  p.gravity_form = limb::GravityForm::paper_eq20;
  return p;
}

mpc::QpLimits paper_limits() {
  mpc::QpLimits limits;
  limits.joint = {{-0.785, 2.051}, {-1.824, -0.01}};
  return limits;
}

mpc::MpcParams paper_mpc_params() {
  mpc::MpcParams params;
  params.limits = paper_limits();
  return params;
}

}  // namespace limbmpc::testing
