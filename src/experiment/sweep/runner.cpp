#include "experiment/sweep/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/json.hpp"
#include "common/version.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/sweep/progress.hpp"
#include "experiment/sweep/report.hpp"
#include "experiment/sweep/run_folder.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/sweep/sweep.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_output.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  return host;
}

std::vector<const TrialSpec*> shard_of(const Sweep& sweep, const RunOptions& o) {
  std::vector<const TrialSpec*> mine;
  for (const TrialSpec& t : sweep.trials)
    if (t.index % o.shard_count == o.shard_index) mine.push_back(&t);
  return mine;
}

int print_dry_run(const Sweep& sweep, const std::vector<const TrialSpec*>& mine, const RunOptions& o) {
  std::cout << "# " << mine.size() << " of " << sweep.trials.size() << " trials (shard " << o.shard_index << "/"
            << o.shard_count << "), sweep hash " << sweep.hash << "\n";
  std::cout << "index\tid\tgroup";
  for (const auto& link : sweep.link_names) std::cout << "\tgoal_" << link;
  std::cout << "\tconfig_hash\n";
  for (const TrialSpec* t : mine)
  {
    std::cout << t->index << '\t' << t->id << '\t' << t->group;
    for (const double g : t->goal) std::cout << '\t' << g;
    std::cout << '\t' << t->hash << '\n';
  }
  return 0;
}

// Every distinct scene the trials use (a file, or the MJCF generated for a
// body), compiled once and shared read-only by the workers, keyed by its
// text's digest. Loaded before anything is written, so a scene that does
// not compile is bad input, not a run.
class SceneCache {
 public:
  explicit SceneCache(const std::vector<const TrialSpec*>& trials) {
    for (const TrialSpec* t : trials) {
      try {
        const SceneSource source = scene_source(t->config);
        auto it = scenes_.find(source.digest);
        if (it == scenes_.end())
          it = scenes_.emplace(source.digest, std::make_unique<sim::Scene>(load_scene(source))).first;
        by_trial_[t->index] = it->second.get();
      } catch (const std::exception& e) {
        throw yaml::ConfigError(std::string(e.what()) + " (scene of sweep trial " + t->id + ")");
      }
    }
  }
  const sim::Scene& of(const TrialSpec& t) const { return *by_trial_.at(t.index); }
  std::size_t size() const { return scenes_.size(); }

 private:
  std::map<std::string, std::unique_ptr<sim::Scene>> scenes_;
  std::map<int, const sim::Scene*> by_trial_;
};

struct ProcessRecord {
  std::string started, ended = "running";
  int jobs = 1;
  const RunOptions* options = nullptr;
  const Sweep* sweep = nullptr;
  std::size_t trials = 0;
};

std::string provenance_text(const ProcessRecord& r) {
  std::ostringstream p;
  p << "limbmpc_version: " << kVersion << "\n"
    << "git_commit: " << kGitCommit << "\n"
    << "git_dirty: " << (kGitDirty ? "true" : "false") << "\n"
    << "mujoco_version: " << mj_versionString() << "\n"
    << "compiler: \"" << __VERSION__ << "\"\n"
    << "host: " << host_name() << "\n"
    << "pid: " << getpid() << "\n"
    << "threads: " << r.jobs << "\n"
    << "shard: " << r.options->shard_index << "/" << r.options->shard_count << "\n"
    << "sweep_hash: " << r.sweep->hash << "\n"
    << "trials: " << r.trials << "\n"
    << "started: " << r.started << "\n"
    << "ended: " << r.ended << "\n";
  return p.str();
}

void write_provenance(const RunFolder& folder, const ProcessRecord& record) {
  const std::string text = provenance_text(record);
  const fs::path processes = folder.dir() / "processes";
  fs::create_directories(processes);
  write_file_atomically(processes / (host_name() + "-" + std::to_string(getpid()) + ".yaml"), text);
  write_file_atomically(folder.dir() / "provenance.yaml", text);
}

// Runs one claimed trial and publishes its folder. Throws only when the
// trial's files cannot be written.
bool run_and_write(const TrialSpec& t, const Sweep& sweep, const sim::Scene& scene, const RunFolder& folder,
                   int jobs, std::string& outcome) {
  TrialMeta meta;
  meta.identity = identity_of(t, sweep);
  TrialResult result;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    result = run_trial(scene, t.config);
  } catch (const std::exception& e) {
    meta.crashed = true;
    meta.error = e.what();
    result.metrics.failure = std::string("crashed: ") + e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fs::path scratch = folder.scratch_dir(t.id);
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  write_file_atomically(scratch / "trial.yaml", t.config_text);
  Json timing;
  timing["wall_seconds"] = json_number(wall);
  timing["physics_seconds"] = json_number(result.timing.physics_seconds);
  timing["physics_steps"] = result.timing.physics_steps;
  timing["host"] = host_name();
  timing["threads"] = jobs;
  write_file_atomically(scratch / "wall_time.json", json_text(timing));
  write_trial(scratch, result, meta);  // summary.json last
  folder.publish(scratch, t.id);
  outcome = meta.crashed ? "CRASHED: " + meta.error
                         : result.metrics.success ? "success" : "failed: " + result.metrics.failure;
  return !meta.crashed && result.metrics.success;
}

// Best effort after a failed write (the disk may be full): the next claim
// of the trial removes what is left.
void discard_scratch(const RunFolder& folder, const std::string& id) noexcept {
  std::error_code ec;
  fs::remove_all(folder.scratch_dir(id), ec);
}

}  // namespace

int run_sweep(const RunOptions& o) {
  const Sweep sweep = expand_sweep(o.config, o.overrides);  // throws before anything is written
  const std::vector<const TrialSpec*> mine = shard_of(sweep, o);
  if (o.dry_run) return print_dry_run(sweep, mine, o);
  const SceneCache scenes(mine);

  const RunFolder folder(o.out, sweep, FolderOptions{o.resume, o.allow_changed});
  std::cerr << "limbmpc run: " << folder.dir().string() << ": " << folder.how_opened() << "\n";
  ProcessRecord record;
  record.started = now_iso();
  record.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  record.options = &o;
  record.sweep = &sweep;
  record.trials = mine.size();
  write_provenance(folder, record);

  // Longest trials first (by the allowed time T, which bounds each movement),
  // so that the last worker does not finish long after the others. Only the
  // order of work changes: every file is keyed by the trial's own id.
  std::vector<const TrialSpec*> queue = mine;
  std::stable_sort(queue.begin(), queue.end(), [](const TrialSpec* a, const TrialSpec* b) {
    return allowed_time(a->config.protocol) > allowed_time(b->config.protocol);
  });
  Progress progress(static_cast<int>(queue.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<int> write_failures{0};
  std::atomic<bool> stop{false};

  auto worker = [&] {
    while (!stop) {
      const std::size_t k = next++;
      if (k >= queue.size()) return;
      const TrialSpec& t = *queue[k];
      // Nothing may escape a worker thread (std::terminate would end the
      // sweep): whatever goes wrong is this trial's outcome.
      try {
        if (trial_is_done(folder.trial_dir(t.id), t.hash)) {
          progress.kept(t.id);
          continue;
        }
        const std::optional<FileLock> claim = folder.claim(t.id);
        if (!claim) {
          progress.elsewhere(t.id);
          continue;
        }
        // It may have been finished between the check and the claim.
        if (trial_is_done(folder.trial_dir(t.id), t.hash)) {
          progress.kept(t.id);
          continue;
        }
        folder.remove_scratch(t.id);
        std::string outcome;
        const bool ok = run_and_write(t, sweep, scenes.of(t), folder, record.jobs, outcome);
        progress.ran(t.id, outcome.rfind("CRASHED", 0) == 0, ok, outcome);
        if (o.fail_fast && !ok) stop = true;
      } catch (const std::exception& e) {
        ++write_failures;
        progress.ran(t.id, true, false, std::string("CRASHED: could not write the trial: ") + e.what());
        discard_scratch(folder, t.id);
        if (o.fail_fast) stop = true;
      } catch (...) {
        ++write_failures;
        progress.ran(t.id, true, false, "CRASHED: unknown exception");
        discard_scratch(folder, t.id);
        if (o.fail_fast) stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < record.jobs; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  progress.finish();

  ReportResult report;
  {
    const FileLock lock = folder.lock_for_report();
    report = write_report({folder.dir()}, folder.dir());
  }
  record.ended = now_iso();
  write_provenance(folder, record);
  std::cerr << "limbmpc run: " << report.trials << " of " << report.trials_in_sweep << " trials in "
            << folder.dir().string() << ": " << report.successes << " succeeded, "
            << report.trials - report.successes - report.crashed << " failed, " << report.crashed << " crashed";
  if (progress.elsewhere_count() > 0) std::cerr << "; " << progress.elsewhere_count() << " left to other processes";
  if (write_failures > 0) std::cerr << "; " << write_failures << " could not be written";
  if (stop) std::cerr << " (stopped early: --fail-fast)";
  std::cerr << "\n";
  return (report.crashed > 0 || write_failures > 0 || stop) ? 1 : 0;
}

}  // namespace limbmpc::experiment
