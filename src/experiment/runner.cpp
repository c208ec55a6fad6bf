#include "experiment/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/version.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/report.hpp"
#include "experiment/sweep.hpp"
#include "experiment/trial.hpp"
#include "experiment/trial_output.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string clock_text(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

std::string stored_hash(const fs::path& summary) {
  try {
    const YAML::Node s = YAML::LoadFile(summary.string());
    return s["config_hash"] ? s["config_hash"].as<std::string>() : "";
  } catch (const std::exception&) {
    return "";
  }
}

TrialMeta meta_of(const TrialSpec& t, const Sweep& sweep) {
  TrialMeta m;
  m.index = t.index;
  m.id = t.id;
  m.group = t.group;
  m.goal[0] = t.goal_thigh;
  m.goal[1] = t.goal_shank;
  for (std::size_t k = 0; k < sweep.set_names.size(); ++k) m.variations.push_back({sweep.set_names[k], t.labels[k]});
  m.config_hash = t.hash;
  return m;
}

}  // namespace

int run_sweep(const RunOptions& o) {
  const Sweep sweep = expand_sweep(o.config, o.overrides);  // throws before anything is written
  std::vector<const TrialSpec*> mine;
  for (const TrialSpec& t : sweep.trials)
    if (t.index % o.shard_count == o.shard_index) mine.push_back(&t);

  if (o.dry_run) {
    std::cout << "# " << mine.size() << " of " << sweep.trials.size() << " trials (shard " << o.shard_index << "/"
              << o.shard_count << "), sweep hash " << sweep.hash << "\n";
    std::cout << "index\tid\tgroup\tgoal_thigh\tgoal_shank\tconfig_hash\n";
    for (const TrialSpec* t : mine)
      std::cout << t->index << '\t' << t->id << '\t' << t->group << '\t' << t->goal_thigh << '\t' << t->goal_shank
                << '\t' << t->hash << '\n';
    return 0;
  }

  const fs::path out = o.out;
  const fs::path trials_dir = out / "trials";
  if (fs::exists(out / "config.yaml")) {
    if (!o.resume)
      throw yaml::ConfigError(out.string() + ": already holds a run; pass --resume to continue it or choose another --out");
    const YAML::Node old = YAML::LoadFile((out / "provenance.yaml").string());
    const std::string old_hash = old["sweep_hash"] ? old["sweep_hash"].as<std::string>() : "";
    if (old_hash != sweep.hash && !o.allow_changed)
      throw yaml::ConfigError(out.string() + ": the config changed since this run was started (sweep hash " + old_hash +
                              " -> " + sweep.hash + "); pass --allow-changed to rerun the trials whose config changed");
  }
  fs::create_directories(trials_dir);
  // Leftovers of interrupted trials.
  for (const auto& entry : fs::directory_iterator(trials_dir))
    if (entry.path().filename().string().find(".partial") != std::string::npos) fs::remove_all(entry.path());

  const std::string started = now_iso();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  auto write_provenance = [&](const std::string& ended) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    std::ostringstream p;
    p << "limbmpc_version: " << kVersion << "\n"
      << "git_commit: " << kGitCommit << "\n"
      << "git_dirty: " << (kGitDirty ? "true" : "false") << "\n"
      << "mujoco_version: " << mj_versionString() << "\n"
      << "compiler: \"" << __VERSION__ << "\"\n"
      << "host: " << host << "\n"
      << "threads: " << jobs << "\n"
      << "shard: " << o.shard_index << "/" << o.shard_count << "\n"
      << "sweep_hash: " << sweep.hash << "\n"
      << "trials: " << mine.size() << "\n"
      << "started: " << started << "\n"
      << "ended: " << ended << "\n";
    write_file_atomically(out / "provenance.yaml", p.str());
  };
  write_file_atomically(out / "config.yaml", sweep.resolved);
  write_provenance("running");

  const sim::Scene scene = sim::Scene::load(scene_path(sweep.trials.front().config));
  // Longest trials first (by the allowed time T, which bounds each movement),
  // so that the last worker does not finish long after the others. Only the
  // order of work changes: every file is keyed by the trial's own index.
  std::vector<const TrialSpec*> queue = mine;
  std::stable_sort(queue.begin(), queue.end(), [](const TrialSpec* a, const TrialSpec* b) {
    return allowed_time(a->config.protocol) > allowed_time(b->config.protocol);
  });
  std::vector<double> wall(sweep.trials.size(), -1.0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0}, failed{0}, crashed{0}, skipped{0};
  std::atomic<bool> stop{false};
  std::mutex log_mutex;
  const bool terminal = isatty(STDERR_FILENO);
  const auto begin = std::chrono::steady_clock::now();

  auto log = [&](const TrialSpec& t, const std::string& what) {
    const std::lock_guard<std::mutex> lock(log_mutex);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const int finished = done.load();
    const int ran = finished - skipped.load();
    const double eta = ran > 0 ? elapsed / ran * (static_cast<int>(mine.size()) - finished) : 0.0;
    if (terminal)
      std::cerr << "\r\033[K[" << finished << "/" << mine.size() << "] " << failed << " failed, " << crashed
                << " crashed, " << clock_text(elapsed) << " elapsed, ETA " << clock_text(eta) << "  " << t.id << ": " << what
                << std::flush;
    else
      std::cerr << "[" << finished << "/" << mine.size() << "] " << t.id << ": " << what << " (" << failed << " failed, "
                << crashed << " crashed, " << clock_text(elapsed) << " elapsed, ETA " << clock_text(eta) << ")\n";
  };

  auto worker = [&] {
    for (;;) {
      if (stop) return;
      const std::size_t k = next++;
      if (k >= queue.size()) return;
      const TrialSpec& t = *queue[k];
      const fs::path final_dir = trials_dir / t.id;
      if (fs::exists(final_dir / "summary.json") && stored_hash(final_dir / "summary.json") == t.hash) {
        ++skipped;
        ++done;
        log(t, "kept (done before, same config)");
        continue;
      }
      const fs::path partial = trials_dir / (t.id + ".partial-" + std::to_string(getpid()));
      TrialMeta meta = meta_of(t, sweep);
      TrialResult result;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        result = run_trial(scene, t.config);
      } catch (const std::exception& e) {
        meta.crashed = true;
        meta.error = e.what();
        result.metrics.failure = std::string("crashed: ") + e.what();
      }
      wall[t.index] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fs::remove_all(partial);
      write_trial(partial, result, meta);
      write_file_atomically(partial / "trial.yaml", t.config_text);
      fs::remove_all(final_dir);
      fs::rename(partial, final_dir);
      if (meta.crashed) ++crashed;
      else if (!result.metrics.success) ++failed;
      ++done;
      log(t, meta.crashed ? "CRASHED: " + meta.error
                          : result.metrics.success ? "success" : "failed: " + result.metrics.failure);
      if (o.fail_fast && (meta.crashed || !result.metrics.success)) stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (terminal) std::cerr << "\n";

  // Timings apart from summary.csv, which must not depend on the machine.
  std::ostringstream timing;
  timing << "index,id,wall_seconds\n";
  for (const TrialSpec* t : mine)
    if (wall[t->index] >= 0.0) timing << t->index << ',' << t->id << ',' << wall[t->index] << '\n';
  write_file_atomically(out / "timing.csv", timing.str());
  const ReportResult report = write_report({out}, out);
  write_provenance(now_iso());
  std::cerr << "limbmpc run: " << report.trials << " trials in " << out.string() << ": " << report.successes
            << " succeeded, " << report.trials - report.successes - report.crashed << " failed, " << report.crashed
            << " crashed" << (stop ? " (stopped early: --fail-fast)" : "") << "\n";
  return (crashed > 0 || stop) ? 1 : 0;
}

}  // namespace limbmpc::experiment
