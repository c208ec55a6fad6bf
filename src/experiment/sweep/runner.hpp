// Running a sweep: trials in parallel (each worker its own mjModel copy and
// mjData, every distinct scene file loaded once), in a run folder that
// several processes may share (experiment/sweep/run_folder.hpp): each trial is
// claimed by a lock, written to a scratch folder and renamed into
// trials/<id>/ when whole, so a killed sweep leaves only whole trials and
// no trial runs twice. --resume keeps trials whose stored config hash
// matches and reruns crashed ones. Afterwards the report is rebuilt
// (experiment/sweep/report.hpp).
#pragma once

#include <string>
#include <vector>

namespace limbmpc::experiment {

struct RunOptions {
  std::string config;
  std::vector<std::string> overrides;
  int jobs = 0;                   // 0: every core
  int shard_index = 0, shard_count = 1;
  bool resume = false;
  bool allow_changed = false;     // resume although the config changed
  bool dry_run = false;
  bool fail_fast = false;         // stop scheduling after the first failed or crashed trial
  std::string out;
};

// Returns the process exit code: 0 when every trial this process was given
// ran or was kept and summary.csv has no crashed row; 1 when a row is
// crashed, a trial could not be written, or fail-fast stopped the sweep.
// Bad input throws (yaml::ConfigError) before anything is written.
int run_sweep(const RunOptions& options);

}  // namespace limbmpc::experiment
