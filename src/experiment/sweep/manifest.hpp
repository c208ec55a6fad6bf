// A run folder's manifest.json: which trials the sweep has (all of them,
// whatever shard a process runs), with the config hash each must have.
// The report reads it to tell current trials from stale and missing ones.
#pragma once

#include <filesystem>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "experiment/sweep/sweep.hpp"
#include "experiment/protocol/trial_identity.hpp"

namespace limbmpc::experiment {

struct Manifest {
  std::string sweep_hash;
  std::vector<std::string> set_names;
  // The limb's link names (goal and R^2 columns); written only when they
  // are not the leg's, so a leg run's manifest is what it always was.
  std::vector<std::string> link_names = {"thigh", "shank"};
  std::vector<TrialIdentity> trials;  // in index order
};

TrialIdentity identity_of(const TrialSpec& trial, const Sweep& sweep);
Manifest manifest_of(const Sweep& sweep);

// manifest.json in `run_dir`: written atomically; reading throws
// std::runtime_error naming the file when it is absent or malformed.
void write_manifest(const std::filesystem::path& run_dir, const Manifest& manifest);
Manifest read_manifest(const std::filesystem::path& run_dir);

}  // namespace limbmpc::experiment
