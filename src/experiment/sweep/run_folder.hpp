// A sweep's run folder, shared safely between processes.
//
//   <run>/config.yaml        the resolved sweep config
//   <run>/manifest.json      every trial of the sweep and its config hash
//   <run>/provenance.yaml    the last process's build, host and times
//   <run>/processes/         one provenance file per process that ran here
//   <run>/trials/<id>/       finished trials (published by rename)
//   <run>/.locks/            lock files (flock): the folder's, the opening
//                            gate (open) and one per trial
//
// Every process running in the folder holds a shared lock on it for its
// whole run, so a newcomer can tell whether anyone is live. Before a trial
// runs, its process takes that trial's exclusive lock, and the lock, not a
// file's existence, decides who runs it: two processes (duplicate starts or
// shards of one sweep in one folder) never run a trial twice, and a
// SIGKILLed process leaves no lock behind. A trial is written into
// trials/<id>.partial-<host>-<pid>/ and renamed into place when whole.
//
// Opening is serialised by an exclusive lock on .locks/open, held from
// before the folder lock is tried until this process holds its shared
// lock: converting exclusive to shared is not atomic with flock, and
// without the gate a --resume --allow-changed could take the exclusive lock
// in that gap and rewrite config.yaml under a live run. Locks and temporary
// names (.tmp<host>-<pid>, .partial-<host>-<pid>) are meant for a folder
// shared between the hosts of a cluster; what flock means on NFS and
// Lustre is in common/file_lock.hpp.
//
// --out must be a folder or not exist: a file there (or above it) is
// refused as bad input before anything is written.
//
// Opening rules: a new or empty folder is created; a folder another live
// process is running joins that run if the sweep is the same (refused if
// not); an idle folder that holds a run needs --resume, and --allow-changed
// if the sweep changed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "common/file_lock.hpp"
#include "experiment/sweep/manifest.hpp"
#include "experiment/sweep/sweep.hpp"

namespace limbmpc::experiment {

struct FolderOptions {
  bool resume = false;
  bool allow_changed = false;
};

class RunFolder {
 public:
  // Opens or creates `dir` for `sweep` (see the rules above). Throws
  // yaml::ConfigError with a message that says what to do when refused.
  RunFolder(std::filesystem::path dir, const Sweep& sweep, const FolderOptions& options);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path trials_dir() const { return dir_ / "trials"; }
  std::filesystem::path trial_dir(const std::string& id) const { return trials_dir() / id; }
  bool joined_live_run() const { return joined_; }
  // How opening went, for the log ("created", "resumed", "joined a live run", ...).
  const std::string& how_opened() const { return how_; }

  // Exclusive claim on one trial, or nullopt when another process holds it.
  std::optional<FileLock> claim(const std::string& id) const;
  // This process's scratch folder for trial `id`; remove_scratch removes
  // every process's scratch of that trial (call only while holding the claim).
  std::filesystem::path scratch_dir(const std::string& id) const;
  void remove_scratch(const std::string& id) const;
  // Moves a whole scratch folder into trials/<id>, replacing an older one.
  void publish(const std::filesystem::path& scratch, const std::string& id) const;

  // Taken around writing the folder's report, so that of two processes
  // finishing at once the later writer has also read the later state.
  FileLock lock_for_report() const;

 private:
  void remove_orphan_scratch() const;

  std::filesystem::path dir_;
  std::string scratch_suffix_;  // host-pid
  std::optional<FileLock> folder_lock_;
  bool joined_ = false;
  std::string how_;
};

// True when trials/<id>/summary.json is a finished, uncrashed trial with
// this config hash (a crashed trial is rerun on resume).
bool trial_is_done(const std::filesystem::path& trial_dir, const std::string& config_hash);

// --out must be a folder or not exist yet: throws yaml::ConfigError (bad
// input, nothing written) when it, or a folder above it, is a file.
void check_out_is_a_folder(const std::filesystem::path& dir);

// A lock file in `dir`/.locks (for the report command, which has no RunFolder).
FileLock lock_report_of(const std::filesystem::path& dir);

}  // namespace limbmpc::experiment
