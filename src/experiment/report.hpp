// Collecting trial folders into tables: summary.csv (one row per trial,
// every metric, in expansion order; no wall-clock figures, so it is
// byte-identical between runs) and, for sweeps with groups, table.csv and
// table.md in the shape of the paper's Table I. Works on one run folder or
// several shard folders at once.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace limbmpc::experiment {

struct ReportResult {
  int trials = 0, successes = 0, crashed = 0;
  bool grouped = false;
};

// Reads <dir>/trials/*/summary.json of every dir; writes into `out`.
// Throws std::runtime_error for trials that appear twice with different ids' data.
ReportResult write_report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace limbmpc::experiment
