// Who a trial is within its sweep: stored in the manifest and in each
// trial's summary.json beside its metrics.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace limbmpc::experiment {

struct TrialIdentity {
  int index = 0;
  std::string id;
  std::string group;  // table row it belongs to ("" without groups)
  std::vector<double> goal = {0.0, 0.0};  // one angle per link
  std::vector<std::pair<std::string, std::string>> variations;  // set name, option name
  std::string config_hash;
};

}  // namespace limbmpc::experiment
