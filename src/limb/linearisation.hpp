// The linear model of Sec. III-C: dq/dx_eq (Eq. 17) and df/dx_eq (Eq. 19).
#pragma once

#include <stdexcept>
#include <string>

#include "limb/limb_model.hpp"

namespace limbmpc::limb {

// The m x m matrix dg/dq + dh/dq + J^T K J is singular or too badly
// conditioned to invert: the model cannot predict how the limb moves.
class SingularLinearisation : public std::runtime_error {
 public:
  SingularLinearisation(const std::string& what, double condition_number)
      : std::runtime_error(what), condition_number_(condition_number) {}
  double condition_number() const { return condition_number_; }

 private:
  double condition_number_;
};

struct Linearisation {
  JointPerContact dq_dxeq;   // m x nd
  ContactMatrix df_dxeq;     // nd x nd
  JointMatrix stiffness;     // the inverted matrix, dg/dq + dh/dq + J^T K J (+ geometric term)
  double condition_number = 0.0;
};

struct LinearisationOptions {
  // Largest condition number of the stiffness matrix accepted before
  // SingularLinearisation is thrown.
  double max_condition_number = 1e10;
  // Eq. 17 holds J constant between steps. With include_geometric_stiffness
  // the derivative of J^T is kept too (needs the current contact force f),
  // giving the exact derivative of the equilibrium q(x_eq).
  bool include_geometric_stiffness = false;
};

// Eq. 17 / Eq. 19 at configuration q. `force` is f_robot (only used with
// include_geometric_stiffness).
Linearisation linearise(const LimbModel& model, const JointVector& q,
                        const LinearisationOptions& options = {},
                        const ContactVector* force = nullptr);

}  // namespace limbmpc::limb
