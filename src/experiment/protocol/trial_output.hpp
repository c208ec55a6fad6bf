// A trial's files: steps.csv (one row per MPC step), summary.json (the
// metrics, who the trial is and which build ran it) and timing.csv
// (wall-clock solve times, kept apart so that the other two are
// byte-identical between runs). Every file is written atomically and synced
// (common/atomic_file.hpp), summary.json last.
#pragma once

#include <filesystem>
#include <string>

#include "common/json.hpp"
#include "experiment/protocol/trial.hpp"
#include "experiment/protocol/trial_identity.hpp"

namespace limbmpc::experiment {

struct TrialMeta {
  TrialIdentity identity;
  bool crashed = false;
  std::string error;  // what a crashed trial threw
};

// The summary.json document (metrics, identity, limbmpc version and commit).
Json summary_json(const TrialResult& trial, const TrialMeta& meta);

// steps.csv's exact bytes (a replay compares them with the stored file).
std::string steps_csv_text(const TrialResult& trial);
// trace.csv's bytes: one row per trace sample (output.trace_hz), the true
// state at the physics rate; written by write_trial when there is a trace.
std::string trace_csv_text(const TrialResult& trial);
void write_steps_csv(const std::filesystem::path& path, const TrialResult& trial);
void write_summary_json(const std::filesystem::path& path, const TrialResult& trial, const TrialMeta& meta);
void write_timing_csv(const std::filesystem::path& path, const TrialResult& trial);

// All three into `dir` (created if needed), summary.json last, then the
// folder is synced.
void write_trial(const std::filesystem::path& dir, const TrialResult& trial, const TrialMeta& meta);

// Who a trial run on its own is (`limbmpc trial --out DIR`, Python's
// run_trial(out=DIR)): id the folder's name, its goal and config hash.
TrialMeta standalone_trial_meta(const std::filesystem::path& dir, const Config& config);
// A trial run on its own, written as `limbmpc trial` writes it: trial.yaml
// first (with it the folder can be re-simulated), then write_trial.
TrialMeta write_trial_folder(const std::filesystem::path& dir, const Config& config, const TrialResult& trial);

}  // namespace limbmpc::experiment
