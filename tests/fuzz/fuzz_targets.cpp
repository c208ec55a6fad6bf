#include "fuzz_targets.hpp"

#include <cxxabi.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <typeinfo>

#include "cli/qp_file.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/config/config.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/sweep/sweep.hpp"

namespace limbmpc::fuzz {
namespace {

// Trials whose configs are re-read after a sweep expands: enough to cover
// every variation set without making large sweeps slow to fuzz.
constexpr std::size_t kTrialsChecked = 16;
constexpr std::size_t kTrialsReexpanded = 2000;

std::string type_name(const std::exception& e) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? name.get() : typeid(e).name();
}

// Call from a catch block: names the exception that should not have escaped.
[[noreturn]] void unexpected_exception(const std::string& what) {
  try {
    throw;
  } catch (const std::exception& e) {
    throw Violation(what + " threw " + type_name(e) + ": " + e.what());
  } catch (...) {
    throw Violation(what + " threw something that is not a std::exception");
  }
}

// Reads a positive decimal at m[i...]; advances i.
long read_count(std::string_view m, std::size_t& i) {
  long v = 0;
  const std::size_t start = i;
  while (i < m.size() && m[i] >= '0' && m[i] <= '9' && i - start < 9) v = v * 10 + (m[i++] - '0');
  return i == start ? -1 : v;
}

// "name:LINE:COL: what", LINE and COL >= 1 and LINE within the text.
bool names_a_position(std::string_view m, std::string_view name, std::string_view text) {
  if (m.substr(0, name.size()) != name || m.size() <= name.size() || m[name.size()] != ':') return false;
  std::size_t i = name.size() + 1;
  const long line = read_count(m, i);
  if (line < 1 || i >= m.size() || m[i++] != ':') return false;
  const long column = read_count(m, i);
  if (column < 1 || i + 2 >= m.size() || m.substr(i, 2) != ": ") return false;
  const long lines = 1 + static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  return line <= lines;
}

bool from_set(std::string_view m) { return m.substr(0, 6) == "--set " || m.substr(0, 6) == "--set:"; }

void expect_config_error(const std::string& message, std::string_view name, std::string_view text) {
  if (!names_a_position(message, name, text) && !from_set(message))
    throw Violation("error without " + std::string(name) + ":line:col or --set: " + message);
}

// What every accepted config must also satisfy.
void check_accepted(const experiment::Config& c, const std::string& what) {
  const std::string dump = experiment::dump_config(c);
  experiment::Config again;
  try {
    again = experiment::parse_config(dump, "dump.yaml");
  } catch (...) {
    unexpected_exception("re-reading the dump of " + what + "\n" + dump + "\n");
  }
  if (experiment::dump_config(again) != dump)
    throw Violation("the dump of " + what + " reads back differently:\n" + dump + "\nthen\n" + experiment::dump_config(again));
  try {
    experiment::world_limb(c);
    experiment::controller_limb(c);
  } catch (...) {
    unexpected_exception("building the leg models of " + what);
  }
}

}  // namespace

SplitInput split_overrides(std::string_view input) {
  SplitInput out;
  std::size_t at = 0;
  while (at < input.size()) {
    const std::size_t end = input.find('\n', at);
    const std::size_t next = end == std::string_view::npos ? input.size() : end + 1;
    const std::string_view line = input.substr(at, next - at);
    if (line.substr(0, 6) == "--set " && static_cast<int>(out.overrides.size()) < kMaxOverrides) {
      std::string_view value = line.substr(6);
      if (!value.empty() && value.back() == '\n') value.remove_suffix(1);
      out.overrides.emplace_back(value);
    } else {
      out.text += line;
    }
    at = next;
  }
  return out;
}

void config_target(std::string_view input) {
  const SplitInput in = split_overrides(input);
  experiment::Config c;
  try {
    c = experiment::parse_config(in.text, "fuzz.yaml", in.overrides);
  } catch (const yaml::ConfigError& e) {
    expect_config_error(e.what(), "fuzz.yaml", in.text);
    return;
  } catch (...) {
    unexpected_exception("parse_config");
  }
  check_accepted(c, "the accepted config");
}

// Without a sweep section, expanding must do what parse_config does: the
// same error, or one trial with the same config.
static void compare_with_parse_config(const SplitInput& in, const experiment::Sweep* sweep, const std::string& error) {
  bool plain = in.text.find("sweep") == std::string::npos;
  for (const auto& o : in.overrides) plain = plain && o.find("sweep") == std::string::npos;
  if (!plain) return;
  std::string config_error, config_text;
  try {
    config_text = experiment::dump_config(experiment::parse_config(in.text, "fuzz.yaml", in.overrides));
  } catch (const yaml::ConfigError& e) {
    config_error = e.what();
  } catch (...) {
    return;  // the config target reports it
  }
  if (!sweep && error != config_error)
    throw Violation("expand_sweep_text says\n  " + error + "\nwhere parse_config says\n  " +
                    (config_error.empty() ? "nothing" : config_error));
  if (sweep && (sweep->trials.size() != 1 || sweep->trials[0].config_text != config_text))
    throw Violation("a config without a sweep section expands differently from parse_config" +
                    (config_error.empty() ? "" : ", which says " + config_error));
}

void sweep_target(std::string_view input) {
  const SplitInput in = split_overrides(input);
  experiment::Sweep s;
  try {
    s = experiment::expand_sweep_text(in.text, "fuzz.yaml", in.overrides);
  } catch (const yaml::ConfigError& e) {
    expect_config_error(e.what(), "fuzz.yaml", in.text);
    compare_with_parse_config(in, nullptr, e.what());
    return;
  } catch (...) {
    unexpected_exception("expand_sweep_text");
  }
  compare_with_parse_config(in, &s, "");
  if (s.trials.empty()) throw Violation("a sweep without trials");
  for (std::size_t i = 0; i < std::min(s.trials.size(), kTrialsChecked); ++i) {
    const experiment::TrialSpec& t = s.trials[i];
    if (t.config_text != experiment::dump_config(t.config) || t.hash != experiment::hash_text(experiment::config_identity(t.config)))
      throw Violation("trial " + t.id + ": config_text or hash is not that of its config");
    if (t.config.protocol.goal != t.goal)
      throw Violation("trial " + t.id + " runs to another goal than it is named and tabled for");
    check_accepted(t.config, "trial " + t.id);
  }
  // A run folder's config.yaml must reproduce the run: same trials, same
  // hashes. Checked for sweeps of up to kTrialsReexpanded trials, which keeps
  // every input well within the fuzzer's time limit.
  if (s.trials.size() > kTrialsReexpanded) return;
  experiment::Sweep again;
  try {
    again = experiment::expand_sweep_text(s.resolved, "config.yaml", {});
  } catch (...) {
    unexpected_exception("expanding the resolved config\n" + s.resolved + "\n");
  }
  if (again.hash != s.hash || again.trials.size() != s.trials.size())
    throw Violation("the resolved config expands to another sweep:\n" + s.resolved);
  for (std::size_t i = 0; i < s.trials.size(); ++i)
    if (again.trials[i].id != s.trials[i].id || again.trials[i].group != s.trials[i].group)
      throw Violation("the resolved config renames trial " + s.trials[i].id);
}

void qp_target(std::string_view input) {
  const std::string text(input);
  for (const char* name : {"fuzz.yaml", "fuzz.json"}) {
    try {
      cli::parse_qp_text(text, name);
    } catch (const yaml::ConfigError& e) {
      if (!names_a_position(e.what(), name, text))
        throw Violation(std::string("error without ") + name + ":line:col: " + e.what());
    } catch (...) {
      unexpected_exception(std::string("parse_qp_text as ") + name);
    }
  }
}

}  // namespace limbmpc::fuzz
