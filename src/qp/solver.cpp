#include "qp/solver.hpp"

#include <stdexcept>

#include "qp/active_set_solver.hpp"
#include "qp/nlopt_solver.hpp"

namespace limbmpc::qp {

Backend parse_backend(const std::string& name) {
  if (name == "active_set") return Backend::active_set;
  if (name == "nlopt") return Backend::nlopt;
  throw std::invalid_argument("unknown QP solver '" + name + "' (use active_set or nlopt)");
}

const char* to_string(Backend backend) {
  return backend == Backend::active_set ? "active_set" : "nlopt";
}

std::unique_ptr<QpSolver> make_solver(Backend backend) {
  if (backend == Backend::nlopt) return std::make_unique<NloptSolver>();
  return std::make_unique<ActiveSetSolver>();
}

}  // namespace limbmpc::qp
