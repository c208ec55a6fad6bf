#include "experiment/report.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/json_writer.hpp"
#include "experiment/trial_output.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

// Columns of summary.csv, in order, as they appear in summary.json.
const char* kMetricColumns[] = {
    "success", "failure", "allowed_time", "reached_goal", "time_to_goal", "returned", "time_to_start",
    "mean_slip_cm", "max_slip_cm", "max_contact_shift_cm", "r2_lift_thigh", "r2_lift_shank", "r2_lower_thigh",
    "r2_lower_shank", "mean_r2", "max_force", "platform_contact", "max_trunk_displacement", "mpc_steps",
    "soft_steps", "failed_steps", "qp_iterations", "prediction_rms_q", "change_rms_q", "prediction_rms_f",
    "change_rms_f", "settle_error", "simulated_time"};

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string scalar(const YAML::Node& n) {
  if (!n || n.IsNull()) return "";
  return n.Scalar();
}

struct Stats {
  std::vector<double> v;
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / v.size();
  }
  double sd() const {  // sample standard deviation
    if (v.size() < 2) return v.empty() ? NAN : 0.0;
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / (v.size() - 1));
  }
  double max() const { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }
};

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

ReportResult write_report(const std::vector<fs::path>& dirs, const fs::path& out) {
  std::map<int, YAML::Node> by_index;
  for (const fs::path& dir : dirs) {
    const fs::path trials = dir / "trials";
    if (!fs::exists(trials)) throw std::runtime_error(dir.string() + ": no trials/ folder");
    for (const auto& entry : fs::directory_iterator(trials)) {
      if (!entry.is_directory() || entry.path().filename().string().find(".partial") != std::string::npos) continue;
      const fs::path summary = entry.path() / "summary.json";
      if (!fs::exists(summary)) continue;
      const YAML::Node s = YAML::LoadFile(summary.string());
      const int index = s["index"].as<int>();
      const auto [it, inserted] = by_index.emplace(index, s);
      if (!inserted && scalar(it->second["id"]) != scalar(s["id"]))
        throw std::runtime_error("trial index " + std::to_string(index) + " is " + scalar(it->second["id"]) + " in one folder and " +
                                 scalar(s["id"]) + " in another: these folders are not shards of one sweep");
    }
  }
  ReportResult result;
  std::ostringstream csv;
  std::vector<std::string> set_names;
  if (!by_index.empty())
    for (const auto& kv : by_index.begin()->second["variations"]) set_names.push_back(kv.first.Scalar());
  csv << "index,id,group,goal_thigh,goal_shank";
  for (const auto& s : set_names) csv << ',' << s;
  csv << ",crashed,error";
  for (const char* c : kMetricColumns) csv << ',' << c;
  csv << '\n';
  std::vector<std::string> group_order;
  std::map<std::string, std::vector<YAML::Node>> groups;
  for (const auto& [index, s] : by_index) {
    ++result.trials;
    const bool crashed = s["crashed"] && s["crashed"].as<bool>();
    result.crashed += crashed;
    result.successes += s["success"] && s["success"].as<bool>();
    csv << index << ',' << csv_field(scalar(s["id"])) << ',' << csv_field(scalar(s["group"])) << ','
        << scalar(s["goal"][0]) << ',' << scalar(s["goal"][1]);
    for (const auto& name : set_names) csv << ',' << csv_field(scalar(s["variations"][name]));
    csv << ',' << (crashed ? "true" : "false") << ',' << csv_field(scalar(s["error"]));
    for (const char* c : kMetricColumns) csv << ',' << csv_field(scalar(s[c]));
    csv << '\n';
    const std::string group = scalar(s["group"]);
    if (!group.empty()) {
      if (!groups.count(group)) group_order.push_back(group);
      groups[group].push_back(s);
    }
  }
  fs::create_directories(out);
  write_file_atomically(out / "summary.csv", csv.str());

  result.grouped = !groups.empty();
  if (result.grouped) {
    // The shape of the paper's Table I; means and SDs over successful trials.
    std::ostringstream tcsv, md;
    tcsv << "group,trials,successes,mean_slip_cm,sd_slip_cm,mean_r2,sd_r2,mean_max_force,sd_max_force,max_max_force\n";
    md << "| Group | Success | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | Max Max Force (N) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto& g : group_order) {
      Stats slip, r2, force;
      int ok = 0;
      for (const YAML::Node& s : groups[g]) {
        if (!(s["success"] && s["success"].as<bool>())) continue;
        ++ok;
        slip.v.push_back(s["mean_slip_cm"].as<double>());
        r2.v.push_back(s["mean_r2"].as<double>());
        force.v.push_back(s["max_force"].as<double>());
      }
      const int n = static_cast<int>(groups[g].size());
      tcsv << csv_field(g) << ',' << n << ',' << ok << ',' << json::number(slip.mean()) << ',' << json::number(slip.sd())
           << ',' << json::number(r2.mean()) << ',' << json::number(r2.sd()) << ',' << json::number(force.mean()) << ','
           << json::number(force.sd()) << ',' << json::number(force.max()) << '\n';
      md << "| " << g << " | " << ok << "/" << n << " trials | " << fixed(slip.mean(), 3) << " ± " << fixed(slip.sd(), 3)
         << " | " << fixed(r2.mean(), 4) << " ± " << fixed(r2.sd(), 4) << " | " << fixed(force.mean(), 2) << " ± "
         << fixed(force.sd(), 2) << " | " << fixed(force.max(), 2) << " |\n";
    }
    md << "\nMeans ± sample SD over the successful trials of each group (as the paper's Table I).\n";
    write_file_atomically(out / "table.csv", tcsv.str());
    write_file_atomically(out / "table.md", md.str());
  }
  return result;
}

}  // namespace limbmpc::experiment
