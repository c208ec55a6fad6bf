#include "experiment/sweep/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"
#include "experiment/sweep/manifest.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "sim/limb_description.hpp"

#include <yaml-cpp/yaml.h>

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

// What table.md's legend says of the criteria: the run's own limb and
// thresholds (its resolved config.yaml), the paper's where it has none.
struct Legend {
  std::string noun = "leg";
  double goal_threshold = 0.01;  // rad
  double max_slip = 0.015;       // m
  double hold_time = 5.0;        // s
};

// 1.5, not 1.5000000000000002 (100 x 0.015).
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

Legend legend_of(const fs::path& run_dir) {
  Legend legend;
  const fs::path file = run_dir / "config.yaml";
  if (!fs::exists(file)) return legend;
  try {
    const YAML::Node c = YAML::LoadFile(file.string());
    if (c["limb"])
      if (const sim::LimbDescription* limb = sim::find_limb(c["limb"].as<std::string>())) legend.noun = limb->noun;
    if (c["protocol"]["q_thresh_goal"]) legend.goal_threshold = c["protocol"]["q_thresh_goal"].as<double>();
    if (c["protocol"]["hold_time"]) legend.hold_time = c["protocol"]["hold_time"].as<double>();
    if (c["metrics"]["max_slip"]) legend.max_slip = c["metrics"]["max_slip"].as<double>();
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": cannot read the run's config for the table's legend: " + e.what());
  }
  return legend;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A summary value as a CSV field: numbers shortest round-trip, null empty.
std::string csv_value(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_string()) return csv_field(v.get<std::string>());
  return csv_field(v.dump());
}

// Mean, sample SD and maximum over the finite values given.
struct Stats {
  std::vector<double> v;
  void add(double x) {
    if (std::isfinite(x)) v.push_back(x);
  }
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / v.size();
  }
  double sd() const {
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

struct Found {
  Json summary;
  double wall_seconds = NAN, physics_seconds = NAN;
  long physics_steps = 0;
  std::string timing_error;  // wall_time.json is there but unreadable ("" otherwise)
};

struct StaleFolder {
  std::string folder, reason;
};

bool is_scratch(const std::string& name) {
  return name.find(".partial-") != std::string::npos || name.find(".replaced-") != std::string::npos;
}

// Reads one folder's trials into `found` (by index) or `stale`.
void collect(const fs::path& dir, const Manifest& manifest, std::map<int, Found>& found,
             std::vector<StaleFolder>& stale) {
  std::map<std::string, const TrialIdentity*> by_id;
  for (const TrialIdentity& t : manifest.trials) by_id[t.id] = &t;
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(dir / "trials"))
    if (entry.is_directory() && !is_scratch(entry.path().filename().string())) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& folder : entries) {
    const std::string name = folder.filename().string();
    const auto it = by_id.find(name);
    if (it == by_id.end()) {
      stale.push_back({folder.string(), "not a trial of the sweep"});
      continue;
    }
    Json s;
    try {
      s = read_json_file(folder / "summary.json");
    } catch (const std::exception& e) {
      stale.push_back({folder.string(), std::string("unreadable summary: ") + e.what()});
      continue;
    }
    const std::string hash = s.value("config_hash", "");
    if (hash != it->second->config_hash) {
      stale.push_back({folder.string(), "config changed (hash " + hash + ", the sweep has " + it->second->config_hash + ")"});
      continue;
    }
    const int index = it->second->index;
    if (found.count(index)) {
      stale.push_back({folder.string(), "duplicate: the same trial is also in another folder"});
      continue;
    }
    Found f;
    f.summary = std::move(s);
    // No timing file (a trial written by `limbmpc trial`, say): the CSV
    // cells stay empty. One that is there but cannot be read is reported.
    const fs::path wall = folder / "wall_time.json";
    std::error_code ec;
    if (fs::exists(wall, ec)) {
      try {
        const Json w = read_json_file(wall);
        f.wall_seconds = json_to_double(w.value("wall_seconds", Json()), "wall_seconds");
        f.physics_seconds = json_to_double(w.value("physics_seconds", Json()), "physics_seconds");
        f.physics_steps = w.value("physics_steps", 0L);
      } catch (const std::exception& e) {
        f.wall_seconds = f.physics_seconds = NAN;
        f.physics_steps = 0;
        f.timing_error = e.what();
        if (f.timing_error.find(wall.string()) == std::string::npos) f.timing_error = wall.string() + ": " + f.timing_error;
      }
    }
    found.emplace(index, std::move(f));
  }
}

void write_table(const Manifest& manifest, const std::map<int, Found>& found, const std::vector<std::string>& commits,
                 const Legend& legend, const fs::path& out) {
  // The shape of the paper's Table I; means and SDs over successful trials.
  std::vector<std::string> group_order;
  std::map<std::string, std::vector<const Json*>> rows;
  std::map<std::string, int> planned;
  for (const TrialIdentity& t : manifest.trials) {
    if (t.group.empty()) continue;
    if (!planned.count(t.group)) group_order.push_back(t.group);
    ++planned[t.group];
    if (const auto it = found.find(t.index); it != found.end()) rows[t.group].push_back(&it->second.summary);
  }
  std::ostringstream tcsv, md;
  if (commits.size() > 1) {
    md << "**Warning: these rows come from " << commits.size() << " builds (";
    for (std::size_t i = 0; i < commits.size(); ++i) md << (i ? ", " : "") << commits[i];
    md << "); rerun the sweep with one build to compare like with like.**\n\n";
  }
  tcsv << "group,trials,finished,unreachable,successes,held_goal,held_start,mean_slip_cm,sd_slip_cm,mean_r2,sd_r2,"
          "mean_max_force,sd_max_force,max_max_force,mean_time_to_goal,sd_time_to_goal\n";
  md << "| Group | Success | Held (goal, start) | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | "
        "Max Max Force (N) | Time to goal (s) |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& g : group_order) {
    Stats slip, r2, force, time_to_goal;
    int ok = 0, held_goal = 0, held_start = 0, unreachable = 0;
    for (const Json* s : rows[g]) {
      unreachable += !s->value("reachable", true);
      held_goal += s->value("held_goal", false);
      held_start += s->value("held_start", false);
      if (!s->value("success", false)) continue;
      ++ok;
      slip.add(json_to_double(s->value("mean_slip_cm", Json()), "mean_slip_cm"));
      r2.add(json_to_double(s->value("mean_r2", Json()), "mean_r2"));
      force.add(json_to_double(s->value("max_force", Json()), "max_force"));
      time_to_goal.add(json_to_double(s->value("time_to_goal", Json()), "time_to_goal"));
    }
    const int n = planned[g], finished = static_cast<int>(rows[g].size());
    tcsv << csv_field(g) << ',' << n << ',' << finished << ',' << unreachable << ',' << ok << ',' << held_goal << ','
         << held_start << ',' << format_number(slip.mean()) << ',' << format_number(slip.sd()) << ','
         << format_number(r2.mean()) << ',' << format_number(r2.sd()) << ',' << format_number(force.mean()) << ','
         << format_number(force.sd()) << ',' << format_number(force.max()) << ',' << format_number(time_to_goal.mean())
         << ',' << format_number(time_to_goal.sd()) << '\n';
    std::string notes;
    if (unreachable > 0) notes += std::to_string(unreachable) + " unreachable";
    if (finished < n) notes += (notes.empty() ? "" : ", ") + std::to_string(n - finished) + " not run";
    md << "| " << g << " | " << ok << "/" << n << " trials" << (notes.empty() ? "" : " (" + notes + ")") << " | "
       << held_goal << ", " << held_start << " | " << fixed(slip.mean(), 3) << " ± " << fixed(slip.sd(), 3) << " | "
       << fixed(r2.mean(), 4) << " ± " << fixed(r2.sd(), 4) << " | " << fixed(force.mean(), 2) << " ± "
       << fixed(force.sd(), 2) << " | " << fixed(force.max(), 2) << " | " << fixed(time_to_goal.mean(), 1) << " ± "
       << fixed(time_to_goal.sd(), 1) << " |\n";
  }
  md << "\nSuccess as the paper defines it (Sec. IV-E): the goal, then the start, each reached within "
     << short_number(legend.goal_threshold) << " rad in\nless than T, and no paddle slipping more than "
     << short_number(100.0 * legend.max_slip) << " cm. Held: trials whose " << short_number(legend.hold_time)
     << " s hold at the goal (at the start)\ncompleted, not a criterion. Unreachable: the goal pose puts the "
     << legend.noun << " into the platform (not run, not a\n"
        "success). Means ± sample SD over the successful trials of each group (as the paper's Table I); a metric\n"
        "that is not a number in a trial (an R² of a joint that did not move) is left out.\n";
  write_file_atomically(out / "table.csv", tcsv.str());
  write_file_atomically(out / "table.md", md.str());
}

}  // namespace

std::vector<std::string> metric_columns(const std::vector<std::string>& link_names) {
  // Every key summary.json has from "success" on, in its order.
  std::vector<std::string> keys;
  bool on = false;
  TrialResult empty_trial;
  empty_trial.link_names = link_names;
  const Json empty = summary_json(empty_trial, TrialMeta{});  // named: items() does not extend its life
  for (const auto& [key, value] : empty.items()) {
    on |= key == "success";
    if (on) keys.push_back(key);
  }
  return keys;
}

ReportResult write_report(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw std::runtime_error("report: no run folders given");
  const Manifest manifest = read_manifest(dirs.front());
  for (const fs::path& dir : dirs) {
    if (!fs::exists(dir / "trials")) throw std::runtime_error(dir.string() + ": no trials/ folder");
    const Manifest other = read_manifest(dir);
    if (other.sweep_hash != manifest.sweep_hash)
      throw std::runtime_error(dir.string() + " (sweep hash " + other.sweep_hash + ") and " + dirs.front().string() +
                               " (" + manifest.sweep_hash + ") are not folders of one sweep");
  }
  std::map<int, Found> found;
  std::vector<StaleFolder> stale;
  for (const fs::path& dir : dirs) collect(dir, manifest, found, stale);

  ReportResult result;
  result.trials_in_sweep = static_cast<int>(manifest.trials.size());
  std::ostringstream csv, timing;
  const std::vector<std::string> columns = metric_columns(manifest.link_names);
  csv << "index,id,group";
  for (const auto& link : manifest.link_names) csv << ",goal_" << link;
  for (const auto& s : manifest.set_names) csv << ',' << csv_field(s);
  csv << ",crashed,error,git_commit";
  for (const std::string& c : columns) csv << ',' << c;
  csv << '\n';
  // overhead: the trial's wall time beyond MuJoCo's own step, relative to
  // it (the MPC, sensing, bookkeeping and writing the files).
  timing << "index,id,wall_seconds,physics_seconds,physics_steps,us_per_step,overhead\n";
  std::set<std::string> commits;
  std::vector<std::string> unreadable_timing;
  for (const TrialIdentity& t : manifest.trials) {
    const auto it = found.find(t.index);
    if (it == found.end()) {
      result.missing.push_back(t.id);
      continue;
    }
    const Json& s = it->second.summary;
    ++result.trials;
    const bool crashed = s.value("crashed", false);
    result.crashed += crashed;
    result.successes += s.value("success", false);
    std::string commit = s.value("git_commit", "unknown");
    if (s.value("git_dirty", false)) commit += "-dirty";
    commits.insert(commit);
    csv << t.index << ',' << csv_field(t.id) << ',' << csv_field(t.group);
    for (const double g : t.goal) csv << ',' << format_number(g);
    for (const auto& [set, option] : t.variations) csv << ',' << csv_field(option);
    csv << ',' << (crashed ? "true" : "false") << ',' << csv_field(s.value("error", "")) << ',' << csv_field(commit);
    for (const std::string& c : columns) csv << ',' << csv_value(s.contains(c) ? s[c] : Json());
    csv << '\n';
    const Found& f = it->second;
    if (!f.timing_error.empty()) unreadable_timing.push_back(f.timing_error);
    timing << t.index << ',' << csv_field(t.id) << ',' << format_number(f.wall_seconds) << ','
           << format_number(f.physics_seconds) << ',' << f.physics_steps << ','
           << format_number(f.physics_steps > 0 ? 1e6 * f.physics_seconds / f.physics_steps : NAN) << ','
           << format_number(f.wall_seconds / f.physics_seconds - 1.0) << '\n';
  }
  result.commits.assign(commits.begin(), commits.end());
  result.stale = static_cast<int>(stale.size());

  fs::create_directories(out);
  write_file_atomically(out / "summary.csv", csv.str());
  write_file_atomically(out / "timing.csv", timing.str());
  if (!stale.empty()) {
    std::ostringstream s;
    s << "folder,reason\n";
    for (const StaleFolder& f : stale) s << csv_field(f.folder) << ',' << csv_field(f.reason) << '\n';
    write_file_atomically(out / "stale.csv", s.str());
  } else {
    fs::remove(out / "stale.csv");
  }
  Json r;
  r["sweep_hash"] = manifest.sweep_hash;
  r["trials_in_sweep"] = result.trials_in_sweep;
  r["finished"] = result.trials;
  r["succeeded"] = result.successes;
  r["failed"] = result.trials - result.successes - result.crashed;
  r["crashed"] = result.crashed;
  r["missing"] = result.missing;
  r["stale_folders"] = result.stale;
  r["commits"] = result.commits;
  r["mixed_commits"] = result.mixed_commits();
  if (!unreadable_timing.empty()) r["unreadable_wall_times"] = unreadable_timing;  // only then: older reports stay as they were
  write_file_atomically(out / "report.json", json_text(r));

  result.grouped = std::any_of(manifest.trials.begin(), manifest.trials.end(),
                               [](const TrialIdentity& t) { return !t.group.empty(); });
  if (result.grouped) write_table(manifest, found, result.commits, legend_of(dirs.front()), out);

  if (!stale.empty())
    std::cerr << "limbmpc report: " << stale.size() << " stale trial folder(s) left out of the tables (see "
              << (out / "stale.csv").string() << ")\n";
  for (const std::string& e : unreadable_timing)
    std::cerr << "limbmpc report: WARNING: unreadable wall time (its timing.csv row is empty): " << e << "\n";
  if (result.mixed_commits()) {
    std::cerr << "limbmpc report: WARNING: the rows come from " << result.commits.size() << " builds:";
    for (const auto& c : result.commits) std::cerr << ' ' << c;
    std::cerr << " (rerun the sweep with one build to compare like with like)\n";
  }
  return result;
}

}  // namespace limbmpc::experiment
