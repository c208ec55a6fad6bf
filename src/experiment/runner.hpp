// Running a sweep: trials in parallel (each worker its own mjModel copy and
// mjData), each written to trials/<id>.partial-<pid>/ and renamed to
// trials/<id>/ when complete, so a killed sweep leaves only whole trials;
// --resume skips trials whose stored config hash matches. Afterwards the
// run folder gets config.yaml, provenance.yaml, summary.csv, timing.csv and,
// with groups, table.csv and table.md.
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

// Returns the process exit code: 0 when every trial ran (failures are
// results), 1 when any trial crashed or fail-fast stopped the sweep.
int run_sweep(const RunOptions& options);

}  // namespace limbmpc::experiment
