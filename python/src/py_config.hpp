// The Python Config: the files and overrides it was made from (so that
// Config.set revalidates the whole, as the CLI's --set does) and the result.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "common/json.hpp"
#include "experiment/config/config.hpp"

namespace limbmpc::python {

struct PyConfig {
  std::string path;               // "" : the defaults
  std::vector<std::string> with;  // laid over it, in order (--with)
  std::vector<std::string> set;   // then these (--set), in order
  experiment::Config config;
  void reload();
};

// A JSON document as Python values (json.loads of its text).
pybind11::object json_to_python(const Json& j);

}  // namespace limbmpc::python
