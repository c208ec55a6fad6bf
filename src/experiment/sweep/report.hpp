// Collecting trial folders into tables: summary.csv (one row per current
// trial, every metric, in expansion order; no wall-clock figures, so it is
// byte-identical between runs), timing.csv (wall seconds per trial),
// report.json (counts, missing trials, stale folders, the commits that
// produced the rows) and, for sweeps with groups, table.csv and table.md
// in the shape of the paper's Table I (the only place Table I is computed).
// Works on one run folder or several shard folders of one sweep.
//
// Current trials are those of the folders' manifest whose summary has the
// manifest's config hash. Folders for trials the sweep no longer has, or
// whose config changed, are stale: listed in stale.csv, never in the tables.
#pragma once

#include <filesystem>
#include <array>
#include <string>
#include <vector>

namespace limbmpc::experiment {

struct ReportResult {
  int trials_in_sweep = 0;
  int trials = 0, successes = 0, crashed = 0;  // current, finished trials
  std::vector<std::string> missing;            // ids of the sweep with no current result
  int stale = 0;
  std::vector<std::string> commits;            // git commits of the current rows, sorted
  bool grouped = false;
  bool mixed_commits() const { return commits.size() > 1; }
};

// Reads <dir>/manifest.json and <dir>/trials/*/summary.json of every dir;
// writes into `out`. Throws std::runtime_error when a folder is not a run
// folder or the folders are not of one sweep.
ReportResult write_report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

// The summary.json keys that summary.csv has as metric columns, in order.
// The summary.json keys summary.csv has, for a limb's link names (its R^2
// columns carry them).
std::vector<std::string> metric_columns(const std::vector<std::string>& link_names = {"thigh", "shank"});

}  // namespace limbmpc::experiment
