// The interface every QP backend implements, and the factory that picks one
// by name ("active_set", "nlopt") as configs and the CLI spell it.
#pragma once

#include <memory>
#include <string>

#include "qp/problem.hpp"
#include "qp/result.hpp"

namespace limbmpc::qp {

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  // Solves into `out`, reusing its storage. `warm` is a guess of the active
  // set; backends that cannot use one ignore it.
  virtual void solve(const Problem& problem, Result& out, const ActiveSet* warm) = 0;
  virtual const char* name() const = 0;
};

enum class Backend { active_set, nlopt };

// Throws std::invalid_argument for an unknown name.
Backend parse_backend(const std::string& name);
const char* to_string(Backend backend);
std::unique_ptr<QpSolver> make_solver(Backend backend);

}  // namespace limbmpc::qp
