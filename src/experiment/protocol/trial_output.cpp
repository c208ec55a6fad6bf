#include "experiment/protocol/trial_output.hpp"

#include <sstream>

#include "common/atomic_file.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"
#include "experiment/config/config_dump.hpp"

namespace limbmpc::experiment {
namespace {

void put(std::ostringstream& s, double v) { s << ',' << format_number(v); }
template <class V>
void put_all(std::ostringstream& s, const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) put(s, v[i]);
}

// Numbers as everywhere, texts quoted only when CSV needs it.
void put_diagnostic(std::ostringstream& s, const mpc::Diagnostic& d) {
  if (const auto* x = std::get_if<double>(&d)) s << format_number(*x);
  else if (const auto* n = std::get_if<long long>(&d)) s << *n;
  else {
    const std::string& t = std::get<std::string>(d);
    if (t.find_first_of(",\"\n") == std::string::npos) {
      s << t;
    } else {
      s << '"';
      for (const char c : t) s << (c == '"' ? "\"\"" : std::string(1, c));
      s << '"';
    }
  }
}

}  // namespace

std::string steps_csv_text(const TrialResult& trial) {
  std::ostringstream s;
  // The controller's diagnostics sit between its step kind and the slip
  // columns; a sensing stage's columns come last.
  // Per link ("q_thigh,q_shank"), per paddle ("fn_thigh,fn_shank") and per
  // paddle and axis ("f_thigh_x,f_thigh_z,...").
  const auto names = [](const std::vector<std::string>& of, const std::string& prefix) {
    std::string out;
    for (const auto& n : of) out += "," + prefix + n;
    return out;
  };
  const auto links = [&](const std::string& prefix) { return names(trial.link_names, prefix); };
  const auto paddles = [&](const std::string& prefix) { return names(trial.paddle_names, prefix); };
  const auto axes = [&](const std::string& prefix) {
    std::string out;
    for (const auto& n : trial.paddle_names) out += "," + prefix + n + "_x," + prefix + n + "_z";
    return out;
  };
  s << "time,phase,waypoint" << links("q_") << links("qdes_") << axes("xeq_") << axes("paddle_") << axes("f_")
    << paddles("fn_") << paddles("ft_") << links("qpred_") << axes("fpred_") << ",step";
  for (const std::string& name : trial.diagnostic_names) s << ',' << name;
  s << paddles("slip_") << paddles("contact_shift_") << ",platform";
  if (trial.sensed) s << links("sensed_q_") << axes("sensed_f_");
  s << '\n';
  for (const StepRecord& r : trial.steps) {
    s << format_number(r.time) << ',' << to_string(r.phase) << ',' << r.waypoint;
    put_all(s, r.q);
    put_all(s, r.q_des);
    put_all(s, r.x_eq);
    put_all(s, r.paddle);
    put_all(s, r.force);
    put_all(s, r.normal_force);
    put_all(s, r.tangential_force);
    put_all(s, r.q_predicted);
    put_all(s, r.f_predicted);
    s << ',' << mpc::to_string(r.kind);
    for (std::size_t d = 0; d < trial.diagnostic_names.size(); ++d) {
      s << ',';
      if (d < r.diagnostics.size()) put_diagnostic(s, r.diagnostics[d]);
    }
    put_all(s, r.slip);
    put_all(s, r.contact_shift);
    s << ',' << (r.platform ? 1 : 0);
    if (trial.sensed) {
      put_all(s, r.sensed_q);
      put_all(s, r.sensed_force);
    }
    s << '\n';
  }
  return s.str();
}

std::string trace_csv_text(const TrialResult& trial) {
  std::ostringstream s;
  const auto names = [](const std::vector<std::string>& of, const std::string& prefix) {
    std::string out;
    for (const auto& n : of) out += "," + prefix + n;
    return out;
  };
  std::string axes;
  for (const auto& n : trial.paddle_names) axes += ",f_" + n + "_x,f_" + n + "_z";
  const bool sensed = !trial.trace.empty() && trial.trace.front().sensed_q.size() > 0;
  s << "time,phase" << names(trial.link_names, "q_") << axes << names(trial.paddle_names, "slip_")
    << names(trial.paddle_names, "contacts_") << ",platform,trunk_displacement";
  if (sensed) s << names(trial.link_names, "sensed_q_");
  s << '\n';
  for (const TraceRow& r : trial.trace) {
    s << format_number(r.time) << ',' << to_string(r.phase);
    put_all(s, r.q);
    put_all(s, r.force);
    put_all(s, r.slip);
    for (Eigen::Index i = 0; i < r.contacts.size(); ++i) s << ',' << static_cast<int>(r.contacts[i]);
    s << ',' << (r.platform ? 1 : 0);
    put(s, r.trunk_displacement);
    if (sensed) put_all(s, r.sensed_q);
    s << '\n';
  }
  return s.str();
}

void write_steps_csv(const std::filesystem::path& path, const TrialResult& trial) {
  write_file_atomically(path, steps_csv_text(trial));
}

Json summary_json(const TrialResult& trial, const TrialMeta& meta) {
  const TrialMetrics& m = trial.metrics;
  const TrialIdentity& t = meta.identity;
  Json j;
  j["index"] = t.index;
  j["id"] = t.id;
  j["group"] = t.group;
  Json goal = Json::array();
  for (const double g : t.goal) goal.push_back(json_number(g));
  j["goal"] = goal;
  Json v = Json::object();
  for (const auto& [set, option] : t.variations) v[set] = option;
  j["variations"] = v;
  j["config_hash"] = t.config_hash;
  j["limbmpc_version"] = kVersion;
  j["git_commit"] = kGitCommit;
  j["git_dirty"] = kGitDirty;
  j["crashed"] = meta.crashed;
  j["error"] = meta.error;
  j["success"] = m.success;
  j["failure"] = m.failure;
  j["allowed_time"] = json_number(m.allowed_time);
  j["reached_goal"] = m.reached_goal;
  j["time_to_goal"] = json_number(m.time_to_goal);
  j["returned"] = m.returned;
  j["time_to_start"] = json_number(m.time_to_start);
  j["reachable"] = m.reachable;
  j["unreachable_reason"] = m.unreachable_reason;
  j["goal_clearance"] = json_number(m.goal_clearance);
  j["path_clearance"] = json_number(m.path_clearance);
  j["planned_path"] = m.planned_path;
  j["held_goal"] = m.held_goal;
  j["hold_goal_deviation"] = json_number(m.hold_goal_deviation);
  j["held_start"] = m.held_start;
  j["hold_start_deviation"] = json_number(m.hold_start_deviation);
  // With a sensing stage the holds were decided on its estimate: its deviations too.
  if (trial.sensed) {
    j["hold_goal_sensed_deviation"] = json_number(m.hold_goal_sensed_deviation);
    j["hold_start_sensed_deviation"] = json_number(m.hold_start_sensed_deviation);
  }
  j["mean_slip_cm"] = json_number(m.mean_slip_cm);
  j["max_slip_cm"] = json_number(m.max_slip_cm);
  j["max_contact_shift_cm"] = json_number(m.max_contact_shift_cm);
  for (int a = 0; a < 2; ++a)
    for (std::size_t k = 0; k < trial.link_names.size(); ++k)
      j[(a == 0 ? "r2_lift_" : "r2_lower_") + trial.link_names[k]] =
          json_number(static_cast<Eigen::Index>(k) < m.r2[a].size() ? m.r2[a][static_cast<Eigen::Index>(k)] : 0.0);
  j["mean_r2"] = json_number(m.mean_r2);
  j["max_force"] = json_number(m.max_force);
  // Per paddle, over every physics step (absent for a trial that never started).
  if (trial.physics.monitored)
    for (std::size_t i = 0; i < trial.paddle_names.size() && static_cast<Eigen::Index>(i) < trial.physics.max_force.size(); ++i)
      j["max_force_" + trial.paddle_names[i]] = json_number(trial.physics.max_force[static_cast<Eigen::Index>(i)]);
  j["platform_contact"] = m.platform_contact;
  j["max_trunk_displacement"] = json_number(m.max_trunk_displacement);
  j["mpc_steps"] = m.mpc_steps;
  j["soft_steps"] = m.soft_steps;
  j["failed_steps"] = m.failed_steps;
  j["qp_iterations"] = m.qp_iterations;
  j["prediction_rms_q"] = json_number(m.prediction_rms_q);
  j["change_rms_q"] = json_number(m.change_rms_q);
  j["prediction_rms_f"] = json_number(m.prediction_rms_f);
  j["change_rms_f"] = json_number(m.change_rms_f);
  j["settle_error"] = json_number(m.settle_error);
  j["simulated_time"] = json_number(m.simulated_time);
  return j;
}

void write_summary_json(const std::filesystem::path& path, const TrialResult& trial, const TrialMeta& meta) {
  write_file_atomically(path, json_text(summary_json(trial, meta)));
}

void write_timing_csv(const std::filesystem::path& path, const TrialResult& trial) {
  std::ostringstream s;
  s << "time,solve_seconds\n";
  for (const StepRecord& r : trial.steps) s << format_number(r.time) << ',' << format_number(r.solve_seconds) << '\n';
  write_file_atomically(path, s.str());
}

void write_trial(const std::filesystem::path& dir, const TrialResult& trial, const TrialMeta& meta) {
  std::filesystem::create_directories(dir);
  write_steps_csv(dir / "steps.csv", trial);
  write_timing_csv(dir / "timing.csv", trial);
  if (!trial.trace.empty()) write_file_atomically(dir / "trace.csv", trace_csv_text(trial));
  write_summary_json(dir / "summary.json", trial, meta);  // last: its presence means complete
  sync_directory(dir);
}

TrialMeta standalone_trial_meta(const std::filesystem::path& dir, const Config& config) {
  TrialMeta meta;
  meta.identity.id = dir.filename().string();
  meta.identity.goal = config.protocol.goal;
  meta.identity.config_hash = hash_text(config_identity(config));
  return meta;
}

TrialMeta write_trial_folder(const std::filesystem::path& dir, const Config& config, const TrialResult& trial) {
  const TrialMeta meta = standalone_trial_meta(dir, config);
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trial.yaml", dump_config(config));
  write_trial(dir, trial, meta);
  return meta;
}

}  // namespace limbmpc::experiment
