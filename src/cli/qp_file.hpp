// Reading a QP from YAML or JSON (keys H, g, A, l, u, lb, ub as nested
// arrays; .inf, -.inf or null for unbounded) with errors that name the
// file, line, column and key.
#pragma once

#include <string>

#include "qp/problem.hpp"
#include "qp/result.hpp"

namespace limbmpc::cli {

// JSON if the name ends in .json, or if it does not end in .yaml/.yml and the
// text starts (after white space) with '{'; YAML otherwise. Both throw
// yaml::ConfigError whose message starts with "name:line:col: ".
qp::Problem load_qp_file(const std::string& path);
qp::Problem parse_qp_text(const std::string& text, const std::string& name);

// "r0:upper,b2:lower": row 0 at its upper side, variable 2 at its lower bound.
qp::ActiveSet parse_active_set(const std::string& text, const qp::Problem& problem);

}  // namespace limbmpc::cli
