#include "bindings.hpp"

#include "common/version.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "limbmpc's C++ core (use the limbmpc package, not this module)";
  m.attr("__version__") = limbmpc::kVersion;
  m.attr("git_commit") = limbmpc::kGitCommit;
  limbmpc::python::bind_config(m);
  limbmpc::python::bind_trials(m);
  limbmpc::python::bind_controllers(m);
  limbmpc::python::bind_env(m);
}
