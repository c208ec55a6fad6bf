// Controllers written in Python: a Python class registered under a name runs
// in trials and sweeps like a built-in one (controller.type: that name).
// Each control step takes the GIL (the trial runs without it), calls the
// instance's step(state, dq_des) and checks what comes back; an exception
// or a wrong answer becomes a failed trial naming the controller and the
// step (experiment/protocol/trial.cpp), never a crash.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "bindings.hpp"
#include "common/schema.hpp"
#include "limb/limb_model.hpp"
#include "mpc/limb_controller.hpp"

namespace py = pybind11;

namespace limbmpc::python {
namespace {

template <class V>
py::array_t<double> array_of(const V& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

Eigen::MatrixXd dense(const limb::ContactJacobian& m) { return m; }

// What a Python controller's step is given.
struct ControllerState {
  py::array_t<double> q, force;  // measured angles (one per link), forces (x, z per paddle)
  double time = 0.0, period = 0.0;
};

// What its constructor is given.
struct ControllerContextView {
  std::string name;
  limb::LimbModel model;
  py::dict options;
};

// The first line of a Python error ("ValueError: ..."), for failure texts.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// A vector of `want` numbers from a Python value, or NaN ones for None.
template <class V>
void read_vector(const py::handle& value, const char* what, Eigen::Index want, const char* of, bool none_is_nan, V& out) {
  if (value.is_none()) {
    if (!none_is_nan) throw std::invalid_argument(std::string(what) + " is None");
    out.setConstant(want, NAN);
    return;
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) throw std::invalid_argument(std::string(what) + " is not a list or array of numbers");
  if (a.size() != want)
    throw std::length_error(std::string(what) + " has " + std::to_string(a.size()) + " values, the limb needs " +
                            std::to_string(want) + " (" + of + ")");
  out.resize(want);
  const double* p = a.data();
  for (Eigen::Index i = 0; i < want; ++i) out[i] = p[i];
}

class PyController final : public mpc::LimbController {
 public:
  PyController(std::string name, py::object instance) : name_(std::move(name)), instance_(std::move(instance)) {
    step_ = instance_.attr("step");
    for (const py::handle h : instance_.attr("diagnostic_names")) names_.push_back(py::str(h));
  }
  ~PyController() override {
    py::gil_scoped_acquire gil;  // the trial ends without the GIL
    step_ = py::object();
    instance_ = py::object();
  }

  const std::vector<std::string>& diagnostic_names() const override { return names_; }

  void step(const mpc::ControlInstant& now, const mpc::MeasuredState& state, const limb::JointVector& dq_des,
            mpc::ControlStep& out) override {
    py::gil_scoped_acquire gil;
    try {
      const py::object answer =
          step_(ControllerState{array_of(state.q), array_of(state.force), now.time, now.period}, array_of(dq_des));
      read_vector(answer.attr("dx_eq"), "dx_eq", state.force.size(), "x and z per paddle", false, out.dx_eq);
      const std::string kind = py::str(answer.attr("kind"));
      if (kind == "hard") out.kind = mpc::StepKind::hard;
      else if (kind == "soft") out.kind = mpc::StepKind::soft;
      else if (kind == "failed") out.kind = mpc::StepKind::failed;
      else throw std::invalid_argument("kind is '" + kind + "', not hard, soft or failed");
      out.reason = py::str(answer.attr("reason"));
      read_vector(answer.attr("q_predicted"), "q_predicted", state.q.size(), "one per link", true, out.q_predicted);
      read_vector(answer.attr("f_predicted"), "f_predicted", state.force.size(), "x and z per paddle", true,
                  out.f_predicted);
      const py::list diagnostics = py::list(answer.attr("diagnostics"));
      if (diagnostics.size() != names_.size())
        throw std::length_error("diagnostics has " + std::to_string(diagnostics.size()) + " values, diagnostic_names " +
                                std::to_string(names_.size()));
      out.diagnostics.resize(names_.size());
      for (std::size_t i = 0; i < names_.size(); ++i) {
        const py::handle d = diagnostics[i];
        if (py::isinstance<py::str>(d)) out.diagnostics[i] = std::string(py::str(d));
        else if (py::isinstance<py::bool_>(d) || py::isinstance<py::int_>(d)) out.diagnostics[i] = d.cast<long long>();
        else out.diagnostics[i] = d.cast<double>();
      }
      out.solver_iterations = answer.attr("solver_iterations").cast<long long>();
    } catch (py::error_already_set& e) {
      throw std::runtime_error(first_line(e.what()));
    } catch (const py::cast_error& e) {
      throw std::invalid_argument(std::string("a value of the wrong type: ") + e.what());
    }
  }

 private:
  std::string name_;
  py::object instance_, step_;
  std::vector<std::string> names_;
};

py::object option_value(const schema::Value& v) {
  return std::visit([](const auto& x) { return py::object(py::cast(x)); }, v);
}

// An option from (name, default, doc, min, max): its type is its default's.
schema::Key option_key(const py::tuple& t) {
  const std::string name = py::str(t[0]);
  const py::handle value = t[1];
  const std::string doc = t[2].is_none() ? std::string() : std::string(py::str(t[2]));
  if (py::isinstance<py::bool_>(value)) return schema::boolean(name, value.cast<bool>(), doc);
  if (py::isinstance<py::int_>(value))
    return schema::integer(name, value.cast<long long>(), t[3].is_none() ? -(1LL << 62) : t[3].cast<long long>(),
                           t[4].is_none() ? (1LL << 62) : t[4].cast<long long>(), doc);
  if (py::isinstance<py::str>(value)) return schema::text(name, value.cast<std::string>(), doc);
  yaml::Range range;
  if (!t[3].is_none()) range.min = t[3].cast<double>();
  if (!t[4].is_none()) range.max = t[4].cast<double>();
  return schema::number(name, value.cast<double>(), range, doc);
}

}  // namespace

void bind_controllers(py::module_& m) {
  py::class_<ControllerState>(m, "ControllerState", "What a controller's step is given")
      .def_readonly("q", &ControllerState::q, "measured link angles from horizontal, rad (one per link)")
      .def_readonly("force", &ControllerState::force, "measured force on the limb, N (x and z per paddle)")
      .def_readonly("time", &ControllerState::time, "s since the trial proper began")
      .def_readonly("period", &ControllerState::period, "s until the next control step (1 / rate_hz)");

  py::class_<limb::LimbModel>(m, "LimbModel", "The controller's planar model of the limb (limb/limb_model.hpp)")
      .def_property_readonly("joints", &limb::LimbModel::joints)
      .def_property_readonly("contacts", [](const limb::LimbModel& l) { return l.params().contacts.size(); })
      .def("contact_points", [](const limb::LimbModel& l, const limb::JointVector& q) { return Eigen::VectorXd(l.contact_points(q)); })
      .def("contact_jacobian", [](const limb::LimbModel& l, const limb::JointVector& q) { return dense(l.contact_jacobian(q)); })
      .def("contact_normals", [](const limb::LimbModel& l, const limb::JointVector& q) { return Eigen::VectorXd(l.contact_normals(q)); })
      .def("contact_tangents", [](const limb::LimbModel& l, const limb::JointVector& q) { return Eigen::VectorXd(l.contact_tangents(q)); })
      .def("gravity", [](const limb::LimbModel& l, const limb::JointVector& q) { return Eigen::VectorXd(l.gravity(q)); })
      .def("passive", [](const limb::LimbModel& l, const limb::JointVector& q) { return Eigen::VectorXd(l.passive(q)); });

  py::class_<ControllerContextView>(m, "ControllerContext", "What a controller is made from")
      .def_readonly("name", &ControllerContextView::name)
      .def_readonly("model", &ControllerContextView::model)
      .def_readonly("options", &ControllerContextView::options);

  m.def(
      "_register_controller",
      [](const std::string& name, const std::string& description, py::object cls, const std::vector<py::tuple>& options) {
        std::vector<schema::Key> keys;
        for (const py::tuple& t : options) keys.push_back(option_key(t));
        // Never freed: the registry outlives the interpreter, and freeing a
        // Python object then would crash at exit.
        auto* held = new py::object(std::move(cls));
        mpc::register_controller(
            name, description,
            [name, held](const mpc::ControllerContext& context) -> std::unique_ptr<mpc::LimbController> {
              py::gil_scoped_acquire gil;
              try {
                py::dict opts;
                for (const auto& [key, value] : context.options.all()) opts[py::str(key)] = option_value(value);
                py::object instance = (*held)(ControllerContextView{name, limb::LimbModel(context.model), opts});
                return std::make_unique<PyController>(name, std::move(instance));
              } catch (py::error_already_set& e) {
                throw std::runtime_error("controller " + name + " could not be made: " + first_line(e.what()));
              }
            },
            std::move(keys));
      },
      py::arg("name"), py::arg("description"), py::arg("cls"), py::arg("options"));

  m.def("controller_names", &mpc::controller_names, "Every registered controller's name");
  m.def("controller_description", &mpc::controller_description);
}

}  // namespace limbmpc::python
