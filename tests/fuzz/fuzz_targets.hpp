// The fuzz targets' entry functions, shared by the libFuzzer binaries (clang,
// ASan + UBSan) and by the corpus replay that ctest runs (the normal build).
//
// Each runs one input through a reader and returns when the reader kept its
// promises: the input parsed, or it threw the documented error type whose
// message starts with "file:line:col: " (or "--set" for an override). Any
// other outcome throws Violation.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace limbmpc::fuzz {

struct Violation : std::logic_error {
  using std::logic_error::logic_error;
};

// Config and sweep inputs: each line "--set key=value" (at most
// kMaxOverrides; later ones stay in the text) is an override, every other
// line is the YAML text.
inline constexpr int kMaxOverrides = 8;
struct SplitInput {
  std::string text;
  std::vector<std::string> overrides;
};
SplitInput split_overrides(std::string_view input);

// experiment::parse_config. An accepted config must also dump and re-read to
// the same text and give a valid world and controller leg.
void config_target(std::string_view input);
// experiment::expand_sweep_text. Every trial's config must re-read to its
// own text and have its goal, and the resolved config.yaml must expand to
// the same sweep.
// Without a sweep section it must agree with parse_config, error included.
void sweep_target(std::string_view input);
// cli::parse_qp_text, once as YAML (fuzz.yaml) and once as JSON (fuzz.json).
void qp_target(std::string_view input);

struct Target {
  const char* name;
  void (*run)(std::string_view);
};
inline constexpr Target kTargets[] = {
    {"config", config_target},
    {"sweep", sweep_target},
    {"qp", qp_target},
};

}  // namespace limbmpc::fuzz
