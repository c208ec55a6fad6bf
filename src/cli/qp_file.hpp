// Reading a QP from YAML or JSON (keys H, g, A, l, u, lb, ub as nested
// arrays; .inf, -.inf or null for unbounded) with errors that name the key
// and line.
#pragma once

#include <string>

#include "qp/problem.hpp"
#include "qp/result.hpp"

namespace limbmpc::cli {

qp::Problem load_qp_file(const std::string& path);

// "r0:upper,b2:lower": row 0 at its upper side, variable 2 at its lower bound.
qp::ActiveSet parse_active_set(const std::string& text, const qp::Problem& problem);

}  // namespace limbmpc::cli
