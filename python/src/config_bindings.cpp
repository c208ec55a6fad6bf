// Configs from Python: the CLI's loading and layering (--with, --set) and
// its validation, errors as limbmpc.ConfigError with the CLI's
// file:line:col text; `limbmpc model`'s document.
#include <pybind11/stl.h>

#include <cmath>
#include <cstdlib>
#include <yaml-cpp/yaml.h>

#include "bindings.hpp"
#include "common/json.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/protocol/model_report.hpp"
#include "py_config.hpp"

namespace py = pybind11;

namespace limbmpc::python {
namespace {

// A resolved config's scalars as Python values: true/false, whole numbers,
// numbers (.inf, .nan included), else words.
py::object scalar(const std::string& text) {
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  if (text == "null" || text == "~") return py::none();
  char* end = nullptr;
  if (!text.empty()) {
    const long long whole = std::strtoll(text.c_str(), &end, 10);
    if (*end == '\0') return py::int_(whole);
    const double number = std::strtod(text.c_str(), &end);
    if (*end == '\0') return py::float_(number);
  }
  if (text == ".inf" || text == "+.inf") return py::float_(INFINITY);
  if (text == "-.inf") return py::float_(-INFINITY);
  if (text == ".nan") return py::float_(NAN);
  return py::str(text);
}

py::object to_python(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.Scalar())] = to_python(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(to_python(item));
      return l;
    }
    case YAML::NodeType::Scalar:
      // A quoted scalar is a word ("1" stays "1").
      return node.Tag() == "!" ? py::object(py::str(node.Scalar())) : scalar(node.Scalar());
    default:
      return py::none();
  }
}

}  // namespace

void PyConfig::reload() { config = experiment::load_layered_config(path, with, set); }

py::object json_to_python(const Json& j) {
  // Never freed: a static py::object would be released after the
  // interpreter has finalised, which crashes at exit.
  static const py::object* loads = new py::object(py::module_::import("json").attr("loads"));
  return (*loads)(json_text(j));
}

void bind_config(py::module_& m) {
  py::register_exception<yaml::ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::class_<PyConfig>(m, "Config", "A validated limbmpc config (use limbmpc.load_config)")
      .def(py::init([](const std::string& path, std::vector<std::string> with, std::vector<std::string> set) {
             PyConfig c;
             c.path = path;
             c.with = std::move(with);
             c.set = std::move(set);
             c.reload();
             return c;
           }),
           py::arg("path"), py::arg("with_"), py::arg("set"))
      .def("_assign",
           [](PyConfig& c, const std::string& assignment) {
             // Validated as a whole, as --set would be; kept only when valid.
             PyConfig changed = c;
             changed.set.push_back(assignment);
             changed.reload();
             c = std::move(changed);
           })
      .def_readonly("path", &PyConfig::path)
      .def_readonly("with_", &PyConfig::with)
      .def_readonly("overrides", &PyConfig::set)
      .def("yaml", [](const PyConfig& c) { return experiment::dump_config(c.config); },
           "The resolved config as limbmpc writes it (trial.yaml)")
      .def("to_dict", [](const PyConfig& c) { return to_python(YAML::Load(experiment::dump_config(c.config))); },
           "The resolved config as nested dicts and lists")
      .def("config_hash", [](const PyConfig& c) { return experiment::hash_text(experiment::config_identity(c.config)); })
      .def_property_readonly("controller", [](const PyConfig& c) { return c.config.controller.type; })
      .def_property_readonly("goal", [](const PyConfig& c) { return c.config.protocol.goal; })
      .def_property_readonly("start", [](const PyConfig& c) { return c.config.protocol.start; })
      .def_property_readonly("link_names", [](const PyConfig& c) { return experiment::limb_description(c.config).link_names(); })
      .def_property_readonly("paddle_names", [](const PyConfig& c) { return experiment::paddle_names(c.config); });

  m.def(
      "_model",
      [](const PyConfig& c, std::vector<double> q, bool world, bool geometric) {
        Json j;
        {
          py::gil_scoped_release free;  // --world loads and steps the scene
          j = experiment::model_json(c.config, {std::move(q), world, geometric});
        }
        return json_to_python(j);
      },
      py::arg("config"), py::arg("q"), py::arg("world") = false, py::arg("geometric") = false);
}

}  // namespace limbmpc::python
