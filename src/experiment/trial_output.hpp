// A trial's files: steps.csv (one row per MPC step), summary.json (the
// metrics) and timing.csv (wall-clock solve times, kept apart so that the
// other two are byte-identical between runs). Each file is written to a
// temporary name and renamed, so a reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "experiment/trial.hpp"

namespace limbmpc::experiment {

// Who the trial is within its sweep, stored in summary.json beside the metrics.
struct TrialMeta {
  int index = 0;
  std::string id;
  std::string group;
  double goal[2] = {0.0, 0.0};
  std::vector<std::pair<std::string, std::string>> variations;  // set name, option name
  std::string config_hash;
  bool crashed = false;
  std::string error;  // what a crashed trial threw
};

void write_steps_csv(const std::filesystem::path& path, const TrialResult& trial);
void write_summary_json(const std::filesystem::path& path, const TrialResult& trial, const TrialMeta& meta);
void write_timing_csv(const std::filesystem::path& path, const TrialResult& trial);

// All three into `dir` (created if needed), summary.json last.
void write_trial(const std::filesystem::path& dir, const TrialResult& trial, const TrialMeta& meta);

// Writes `text` to path atomically (temporary file in the same folder, then rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace limbmpc::experiment
