#include "experiment/trial_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/json_writer.hpp"

namespace limbmpc::experiment {
namespace {

using json::number;

void put(std::ostringstream& s, double v) { s << ',' << number(v); }
template <class V>
void put_all(std::ostringstream& s, const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) put(s, v[i]);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

void write_steps_csv(const std::filesystem::path& path, const TrialResult& trial) {
  std::ostringstream s;
  s << "time,phase,waypoint,q_thigh,q_shank,qdes_thigh,qdes_shank,"
       "xeq_thigh_x,xeq_thigh_z,xeq_shank_x,xeq_shank_z,"
       "paddle_thigh_x,paddle_thigh_z,paddle_shank_x,paddle_shank_z,"
       "f_thigh_x,f_thigh_z,f_shank_x,f_shank_z,fn_thigh,fn_shank,ft_thigh,ft_shank,"
       "qpred_thigh,qpred_shank,fpred_thigh_x,fpred_thigh_z,fpred_shank_x,fpred_shank_z,"
       "step,qp_status,iterations,relaxed,active,slip_thigh,slip_shank,"
       "contact_shift_thigh,contact_shift_shank,platform\n";
  for (const StepRecord& r : trial.steps) {
    s << number(r.time) << ',' << to_string(r.phase) << ',' << r.waypoint;
    put_all(s, r.q);
    put_all(s, r.q_des);
    put_all(s, r.x_eq);
    put_all(s, r.paddle);
    put_all(s, r.force);
    put_all(s, r.normal_force);
    put_all(s, r.tangential_force);
    put_all(s, r.q_predicted);
    put_all(s, r.f_predicted);
    s << ',' << mpc::to_string(r.kind) << ',' << qp::to_string(r.status) << ',' << r.iterations << ','
      << r.relaxed << ',' << r.active;
    put_all(s, r.slip);
    put_all(s, r.contact_shift);
    s << ',' << (r.platform ? 1 : 0) << '\n';
  }
  write_file_atomically(path, s.str());
}

void write_summary_json(const std::filesystem::path& path, const TrialResult& trial, const TrialMeta& meta) {
  const TrialMetrics& m = trial.metrics;
  std::ostringstream s;
  json::Writer w(s);
  w.begin_object();
  w.key("index").value(meta.index);
  w.key("id").value(meta.id);
  w.key("group").value(meta.group);
  w.key("goal").value(std::vector<double>{meta.goal[0], meta.goal[1]});
  w.key("variations").begin_object();
  for (const auto& [set, option] : meta.variations) w.key(set).value(option);
  w.end_object();
  w.key("config_hash").value(meta.config_hash);
  w.key("crashed").value(meta.crashed);
  w.key("error").value(meta.error);
  w.key("success").value(m.success);
  w.key("failure").value(m.failure);
  w.key("allowed_time").value(m.allowed_time);
  w.key("reached_goal").value(m.reached_goal);
  w.key("time_to_goal").value(m.time_to_goal);
  w.key("returned").value(m.returned);
  w.key("time_to_start").value(m.time_to_start);
  w.key("mean_slip_cm").value(m.mean_slip_cm);
  w.key("max_slip_cm").value(m.max_slip_cm);
  w.key("max_contact_shift_cm").value(m.max_contact_shift_cm);
  w.key("r2_lift_thigh").value(m.r2[0][0]);
  w.key("r2_lift_shank").value(m.r2[0][1]);
  w.key("r2_lower_thigh").value(m.r2[1][0]);
  w.key("r2_lower_shank").value(m.r2[1][1]);
  w.key("mean_r2").value(m.mean_r2);
  w.key("max_force").value(m.max_force);
  w.key("platform_contact").value(m.platform_contact);
  w.key("max_trunk_displacement").value(m.max_trunk_displacement);
  w.key("mpc_steps").value(m.mpc_steps);
  w.key("soft_steps").value(m.soft_steps);
  w.key("failed_steps").value(m.failed_steps);
  w.key("qp_iterations").value(static_cast<long long>(m.qp_iterations));
  w.key("prediction_rms_q").value(m.prediction_rms_q);
  w.key("change_rms_q").value(m.change_rms_q);
  w.key("prediction_rms_f").value(m.prediction_rms_f);
  w.key("change_rms_f").value(m.change_rms_f);
  w.key("settle_error").value(m.settle_error);
  w.key("simulated_time").value(m.simulated_time);
  w.end_object();
  w.finish();
  write_file_atomically(path, s.str());
}

void write_timing_csv(const std::filesystem::path& path, const TrialResult& trial) {
  std::ostringstream s;
  s << "time,solve_seconds\n";
  for (const StepRecord& r : trial.steps) s << number(r.time) << ',' << number(r.solve_seconds) << '\n';
  write_file_atomically(path, s.str());
}

void write_trial(const std::filesystem::path& dir, const TrialResult& trial, const TrialMeta& meta) {
  std::filesystem::create_directories(dir);
  write_steps_csv(dir / "steps.csv", trial);
  write_timing_csv(dir / "timing.csv", trial);
  write_summary_json(dir / "summary.json", trial, meta);  // last: its presence means complete
}

}  // namespace limbmpc::experiment
