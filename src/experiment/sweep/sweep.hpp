// Sweeps: a config's `sweep` section expands into trials with stable,
// readable ids. Goals (a list, and/or a thigh x shank grid filtered by the
// knee limit) times the product of named variation sets; each variation is
// a named list of overrides in --set syntax.
//
//   sweep:
//     goals: [{name: goal1, q: [0.628, 0.385]}, [0.471, -0.443]]
//     goal_grid: {thigh: [0.157, 0.314], shank: [-0.4, 0.0], max_knee: -0.01}   # a list per link
//     variations:
//       - name: stiffness
//         options:
//           - {name: k500, set: {paddles[0].stiffness: 500, paddles[1].stiffness: 500}}
//           - {name: k1000}
//     group_by: goal          # goal, a variation set's name, none, or a list
#pragma once

#include <array>
#include <string>
#include <vector>

#include "experiment/config/config.hpp"

namespace limbmpc::experiment {

struct TrialSpec {
  int index = 0;                      // position in the expansion: the order of every table
  std::string id;                     // e.g. goal1-k500
  std::string group;                  // table row it belongs to ("" without groups)
  std::string goal_name;
  std::vector<double> goal;           // one absolute angle per link
  std::vector<std::string> labels;    // one option name per variation set
  Config config;
  std::string config_text;            // dump_config(config)
  std::string hash;                   // of config_text
};

struct Sweep {
  std::vector<TrialSpec> trials;
  std::vector<std::string> set_names;
  std::vector<std::string> link_names = {"thigh", "shank"};  // the limb's (one per sweep)
  std::string group_by;               // "goal", a set name, "none", or names joined by ","
  std::string resolved;               // config.yaml: the base config and the sweep section
  std::string hash;                   // of every trial's id and config
};

// Reads, validates and expands everything; throws yaml::ConfigError before
// anything is written. A config without a sweep section is one trial.
Sweep expand_sweep(const std::string& path, const std::vector<std::string>& overrides);
Sweep expand_sweep_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides);

}  // namespace limbmpc::experiment
