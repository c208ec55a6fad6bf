// The limbmpc Python module's C++ half (limbmpc._core): each file binds one
// part of the API; limbmpc/__init__.py shapes it into the documented one.
#pragma once

#include <pybind11/pybind11.h>

namespace limbmpc::python {

void bind_config(pybind11::module_& m);      // Config, load_config, ConfigError, model
void bind_trials(pybind11::module_& m);      // run_trial, run_sweep
void bind_controllers(pybind11::module_& m); // register_controller, controller_names, LimbModel
void bind_env(pybind11::module_& m);         // LimbEnv's engine

}  // namespace limbmpc::python
