#include "experiment/sweep/run_folder.hpp"

#include <unistd.h>

#include <system_error>

#include "common/atomic_file.hpp"
#include "common/json.hpp"
#include "common/yaml_reader.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;

std::string host_name() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  return host;
}

// "<id>.partial-<host>-<pid>" and "<id>.replaced-<host>-<pid>": the id, or "".
std::string scratch_owner_id(const std::string& name) {
  for (const char* mark : {".partial-", ".replaced-"})
    if (const auto at = name.find(mark); at != std::string::npos) return name.substr(0, at);
  return "";
}

fs::path locks_dir(const fs::path& dir) { return dir / ".locks"; }

}  // namespace

void check_out_is_a_folder(const fs::path& dir) {
  std::error_code ec;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status))
        throw yaml::ConfigError("--out " + dir.string() + ": " + p.string() + " is a file, not a folder; choose another --out");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

bool trial_is_done(const fs::path& trial_dir, const std::string& config_hash) {
  const fs::path summary = trial_dir / "summary.json";
  std::error_code ec;
  if (!fs::exists(summary, ec)) return false;
  try {
    const Json s = read_json_file(summary);
    return s.value("config_hash", "") == config_hash && !s.value("crashed", true);
  } catch (const std::exception&) {
    return false;  // unreadable: run it again
  }
}

FileLock lock_report_of(const fs::path& dir) {
  fs::create_directories(locks_dir(dir));
  return FileLock::lock(locks_dir(dir) / "report", FileLock::Mode::exclusive);
}

RunFolder::RunFolder(fs::path dir, const Sweep& sweep, const FolderOptions& options)
    : dir_(std::move(dir)), scratch_suffix_(host_name() + "-" + std::to_string(getpid())) {
  check_out_is_a_folder(dir_);
  fs::create_directories(locks_dir(dir_));
  const fs::path lock_file = locks_dir(dir_) / "folder";
  // Opening is one process at a time: the gate is held from before the
  // exclusive try until the shared lock is held. flock converts exclusive to
  // shared by dropping one and taking the other, and without the gate a
  // --resume --allow-changed could take the exclusive lock in between and
  // rewrite config.yaml under this (then live) run.
  const FileLock gate = FileLock::lock(locks_dir(dir_) / "open", FileLock::Mode::exclusive);
  const std::string where = dir_.string();
  auto read_hash = [&]() -> std::string {
    try {
      return read_manifest(dir_).sweep_hash;
    } catch (const std::exception& e) {
      throw yaml::ConfigError(std::string(e.what()) + "; choose another --out");
    }
  };
  if (std::optional<FileLock> alone = FileLock::try_lock(lock_file, FileLock::Mode::exclusive)) {
    // Nobody else is running here: create, resume or refuse.
    const bool holds_run = fs::exists(dir_ / "config.yaml") || fs::exists(dir_ / "manifest.json");
    bool write_sweep = !holds_run;
    how_ = "created";
    if (holds_run) {
      const std::string old_hash = read_hash();
      if (!options.resume)
        throw yaml::ConfigError(where + ": already holds a run; pass --resume to continue it or choose another --out");
      how_ = "resumed";
      if (old_hash != sweep.hash) {
        if (!options.allow_changed)
          throw yaml::ConfigError(where + ": the config changed since this run was started (sweep hash " + old_hash +
                                  " -> " + sweep.hash + "); pass --allow-changed to rerun the trials whose config changed");
        write_sweep = true;
        how_ = "resumed with a changed config";
      }
    }
    if (write_sweep) {
      fs::create_directories(trials_dir());
      write_file_atomically(dir_ / "config.yaml", sweep.resolved);
      write_manifest(dir_, manifest_of(sweep));
    }
    alone->relock(FileLock::Mode::shared);
    folder_lock_ = std::move(alone);
  } else {
    // Another process is live here (one still opening holds the gate, so
    // it has its shared lock by now). Join its run if it is the same sweep.
    folder_lock_ = FileLock::lock(lock_file, FileLock::Mode::shared);
    const std::string old_hash = read_hash();
    if (old_hash != sweep.hash)
      throw yaml::ConfigError(where + ": another limbmpc process is running a different sweep here (sweep hash " +
                              old_hash + ", yours " + sweep.hash + "); wait for it to end or choose another --out");
    joined_ = true;
    how_ = "joined a live run (trials are shared; none runs twice)";
  }
  fs::create_directories(trials_dir());
  remove_orphan_scratch();
}

std::optional<FileLock> RunFolder::claim(const std::string& id) const {
  return FileLock::try_lock(locks_dir(dir_) / (id + ".lock"), FileLock::Mode::exclusive);
}

fs::path RunFolder::scratch_dir(const std::string& id) const {
  return trials_dir() / (id + ".partial-" + scratch_suffix_);
}

void RunFolder::remove_scratch(const std::string& id) const {
  for (const auto& entry : fs::directory_iterator(trials_dir()))
    if (scratch_owner_id(entry.path().filename().string()) == id) fs::remove_all(entry.path());
}

void RunFolder::remove_orphan_scratch() const {
  // Scratch folders of killed processes: safe to remove once their trial's
  // claim is ours (a live writer would hold it).
  std::vector<std::string> ids;
  for (const auto& entry : fs::directory_iterator(trials_dir()))
    if (const std::string id = scratch_owner_id(entry.path().filename().string()); !id.empty()) ids.push_back(id);
  for (const std::string& id : ids)
    if (const auto held = claim(id)) remove_scratch(id);
}

void RunFolder::publish(const fs::path& scratch, const std::string& id) const {
  const fs::path final_dir = trial_dir(id);
  std::error_code ec;
  if (fs::exists(final_dir, ec)) {
    // rename(2) cannot replace a non-empty folder: move the old one aside
    // first. A crash in between leaves no trials/<id>, so it reruns.
    const fs::path old = trials_dir() / (id + ".replaced-" + scratch_suffix_);
    fs::remove_all(old);
    rename_durably(final_dir, old);
    rename_durably(scratch, final_dir);
    fs::remove_all(old);
  } else {
    rename_durably(scratch, final_dir);
  }
}

FileLock RunFolder::lock_for_report() const { return lock_report_of(dir_); }

}  // namespace limbmpc::experiment
