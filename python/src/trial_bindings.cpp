// Trials and sweeps from Python through the CLI's own paths: a trial is
// run and its folder written as `limbmpc trial` does (write_trial_folder),
// a sweep is `limbmpc run` (experiment::run_sweep). The GIL is released
// while they run, so trials in Python threads run in parallel.
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>

#include "bindings.hpp"
#include "experiment/sweep/run_folder.hpp"
#include "experiment/sweep/runner.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "py_config.hpp"

namespace py = pybind11;

namespace limbmpc::python {

void bind_trials(py::module_& m) {
  m.def(
      "_run_trial",
      [](const PyConfig& c, const std::string& out) {
        experiment::TrialResult result;
        experiment::TrialMeta meta;
        double wall = 0.0;
        {
          py::gil_scoped_release free;
          if (!out.empty()) experiment::check_out_is_a_folder(out);  // before the trial runs, not after
          const sim::Scene scene = experiment::load_scene(c.config);
          const auto t0 = std::chrono::steady_clock::now();
          result = experiment::run_trial(scene, c.config);
          wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          meta = out.empty() ? experiment::standalone_trial_meta("", c.config)
                             : experiment::write_trial_folder(out, c.config, result);
        }
        py::dict d;
        d["success"] = result.metrics.success;
        d["failure"] = result.metrics.failure;
        d["summary"] = json_to_python(experiment::summary_json(result, meta));
        d["steps_csv"] = experiment::steps_csv_text(result);
        d["wall_seconds"] = wall;
        d["physics_seconds"] = result.timing.physics_seconds;
        d["physics_steps"] = result.timing.physics_steps;
        return d;
      },
      py::arg("config"), py::arg("out"));

  m.def(
      "_run_sweep",
      [](const std::string& path, const std::vector<std::string>& with, const std::vector<std::string>& set,
         const std::string& out, int jobs, bool resume, bool allow_changed, bool fail_fast, int shard_index,
         int shard_count) {
        experiment::RunOptions o;
        o.config = path;
        o.overrides = experiment::layered_overrides(path, with, set);
        o.out = out.empty() ? "runs/" + std::filesystem::path(path).stem().string() : out;
        o.jobs = jobs;
        o.resume = resume;
        o.allow_changed = allow_changed;
        o.fail_fast = fail_fast;
        o.shard_index = shard_index;
        o.shard_count = shard_count;
        int code = 0;
        {
          py::gil_scoped_release free;
          code = experiment::run_sweep(o);
        }
        return py::make_tuple(code, o.out);
      },
      py::arg("path"), py::arg("with_"), py::arg("set"), py::arg("out"), py::arg("jobs"), py::arg("resume"),
      py::arg("allow_changed"), py::arg("fail_fast"), py::arg("shard_index"), py::arg("shard_count"));
}

}  // namespace limbmpc::python
