#include "experiment/sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/number_format.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/config/config_dump.hpp"

namespace limbmpc::experiment {
namespace {

using yaml::Range;
using yaml::Reader;

// An option's overrides stay in the YAML document, found by these indices:
// set as nodes, they keep their file positions (see expand_sweep_text).
// `set` is their key path, for errors.
struct Option {
  std::string name;
  int set_index = 0, option_index = 0;  // sweep.variations[set_index].options[option_index]
  std::string set;
};
struct VariationSet {
  std::string name;
  std::vector<Option> options;
};
struct Goal {
  std::string name;
  std::vector<double> q;  // one absolute angle per link
  bool from_grid = false;
};

// A sweep may not expand into more trials than this: a few lines of YAML
// (a grid, or aliases repeating an options list) can otherwise ask for
// billions and exhaust memory before the first trial runs.
constexpr long kMaxTrials = 100000;

// A count as digits (a product of list sizes may exceed every integer type).
std::string count_text(double n) { return n < 1e15 ? std::to_string(static_cast<long long>(n)) : format_number(n); }

// "t0.6_s0.5" for the leg (thigh, shank): each link's initial and its angle;
// a link's whole name where two share an initial.
std::string goal_label(const std::vector<double>& q, const std::vector<std::string>& links) {
  std::string out;
  for (std::size_t k = 0; k < q.size(); ++k) {
    std::string tag = links[k].substr(0, 1);
    for (std::size_t j = 0; j < links.size(); ++j)
      if (j != k && links[j].substr(0, 1) == tag) tag = links[k];
    if (k > 0) out += "_";
    out += tag;
    out += format_number(q[k]);
  }
  return out;
}

constexpr std::size_t kMaxTrialIdLength = 200;

// Names become trial ids, and ids become folder and lock file names
// (trials/<id>, .locks/<id>.lock): letters, digits, _ . - + only (no '/',
// no NUL), not empty and not starting with '.' (so never "." or "..", and
// never hidden).
bool valid_id_part(const std::string& s) {
  if (s.empty() || s.front() == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+')) return false;
  return true;
}

std::string not_a_file_name(const std::string& name) {
  std::string shown;
  for (char c : name) shown += c == '\0' ? std::string("\\0") : std::string(1, c);
  return "'" + shown + "' is not a plain file name: use letters, digits, _ . - + only, not starting with '.'";
}

std::vector<Goal> read_goals(Reader& sweep, const sim::LimbDescription& limb) {
  std::vector<Goal> goals;
  std::set<std::string> names;
  const int m = limb.link_count();
  const std::vector<std::string> links = limb.link_names();
  std::string shape = "[";
  for (int k = 0; k < m; ++k) shape += (k ? ", " : "") + links[k];
  shape += "]";
  // Two goals of one name would give two trials of one id.
  const auto add = [&](const Goal& g, const YAML::Node& at, const std::string& key) {
    if (!names.insert(g.name).second)
      sweep.fail_node(at, key, "goal '" + g.name + "' occurs twice (goals and goal_grid give each goal once)");
    goals.push_back(g);
  };
  const YAML::Node list = sweep.raw("goals");
  if (list.IsDefined() && !list.IsNull()) {
    if (!list.IsSequence()) sweep.fail("goals", "expected a list of goals (" + shape + " or {name, q})");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "goals[" + std::to_string(i) + "]";
      Goal g{};
      std::vector<double> q;
      if (list[i].IsMap()) {
        Reader item(list[i], sweep.file(), sweep.key_path(key));
        item.read("name", g.name);
        const bool named = item.has("name");
        item.read("q", q, m, Range{-3.2, 3.2});
        item.done();
        if (static_cast<int>(q.size()) != m) item.fail("q", "is required: " + shape);
        if (named && !valid_id_part(g.name)) item.fail("name", not_a_file_name(g.name));
      } else {
        // A bare [thigh, shank]: read it through a one-key mapping so that the
        // strict reader checks it and names it sweep.goals[i] with its line.
        YAML::Node holder;
        holder[key] = list[i];
        Reader tmp(holder, sweep.file(), sweep.path());
        tmp.read(key, q, m, Range{-3.2, 3.2});
        // The reader leaves q alone for a null item ("goals: [~]").
        if (static_cast<int>(q.size()) != m) sweep.fail_node(list[i], key, "expected " + shape + " or {name, q}");
      }
      g.q = q;
      if (g.name.empty()) g.name = goal_label(g.q, links);
      add(g, list[i], key);
    }
  }
  if (sweep.has("goal_grid")) {
    // One list of angles per link, keyed by the link's name; the grid's
    // points are their product, less those past a joint's max_<joint> (or
    // below its min_<joint>) on its relative angle. By default max_<joint>
    // is the MPC's upper limit: for the leg's knee -0.01 rad, no
    // hyperextended knee (Fig. 4's red line).
    Reader grid = sweep.map("goal_grid");
    std::vector<std::vector<double>> values(m);
    std::vector<double> lo(m, -INFINITY), hi(m, INFINITY);
    for (int k = 0; k < m; ++k) grid.read(links[k], values[k], -1, Range{-3.2, 3.2});
    for (int k = 1; k < m; ++k) {
      hi[k] = limb.links[k].limits.second;
      grid.read("max_" + limb.links[k].joint_name, hi[k], Range{-3.2, 3.2});
      grid.read("min_" + limb.links[k].joint_name, lo[k], Range{-3.2, 3.2});
    }
    grid.done();
    double points = 1.0;
    for (int k = 0; k < m; ++k) {
      if (values[k].empty()) grid.fail(links[k], "goal_grid needs a list for each link: " + limb.link_list());
      points *= static_cast<double>(values[k].size());
    }
    if (points > kMaxTrials) grid.fail(links[0], "the grid has more than " + count_text(kMaxTrials) + " goals");
    std::vector<std::size_t> at(m, 0);
    for (;;) {
      Goal g;
      g.from_grid = true;
      bool inside = true;
      for (int k = 0; k < m; ++k) g.q.push_back(values[k][at[k]]);
      for (int k = 1; k < m; ++k) {
        const double rel = g.q[k] - g.q[k - 1];
        inside = inside && rel <= hi[k] + 1e-12 && rel >= lo[k] - 1e-12;
      }
      if (inside) {
        g.name = goal_label(g.q, links);
        add(g, grid.node(), "goal_grid");
      }
      int k = m - 1;  // the last link's angle fastest, as thigh-major before
      while (k >= 0 && ++at[k] == values[k].size()) at[k--] = 0;
      if (k < 0) break;
    }
  } else {
    sweep.raw("goal_grid");
  }
  return goals;
}

std::vector<VariationSet> read_variations(Reader& sweep) {
  std::vector<VariationSet> sets;
  std::set<std::string> set_names;
  for (Reader s : sweep.list_of_maps("variations")) {
    const int set_index = static_cast<int>(sets.size());
    VariationSet set;
    s.read("name", set.name);
    if (!valid_id_part(set.name)) s.fail("name", "every variation set needs a name: " + not_a_file_name(set.name));
    if (!set_names.insert(set.name).second || set.name == "goal" || set.name == "none")
      s.fail("name", "'" + set.name + "' is used twice or reserved");
    std::set<std::string> option_names;
    for (Reader o : s.list_of_maps("options")) {
      Option opt;
      opt.set_index = set_index;
      opt.option_index = static_cast<int>(set.options.size());
      opt.set = o.key_path("set");
      o.read("name", opt.name);
      if (!valid_id_part(opt.name)) o.fail("name", "every option needs a name: " + not_a_file_name(opt.name));
      if (!option_names.insert(opt.name).second) o.fail("name", "'" + opt.name + "' is used twice in this set");
      const YAML::Node overrides = o.raw("set");
      if (overrides.IsDefined() && !overrides.IsNull()) {
        if (!overrides.IsMap()) o.fail("set", "expected a mapping of dotted.key: value");
        std::set<std::string> keys;
        for (const auto& kv : overrides) {
          if (!kv.first.IsScalar() || kv.first.Scalar().empty())
            o.fail_node(kv.first, "set", "keys are dotted.key words, as for --set");
          if (!keys.insert(kv.first.Scalar()).second)
            o.fail_node(kv.first, "set." + kv.first.Scalar(), "duplicate key");
          const std::string& key = kv.first.Scalar();
          if (key == "protocol.goal" || key.rfind("protocol.goal[", 0) == 0)
            o.fail_node(kv.first, "set." + key, "goals are set by sweep.goals and sweep.goal_grid");
          if (key == "limb")
            o.fail_node(kv.first, "set.limb",
                        "a sweep's trials move one limb (its goals, paddles and tables are that limb's): "
                        "make one sweep per limb");
        }
      }
      o.done();
      set.options.push_back(opt);
    }
    if (set.options.empty()) s.fail("options", "a variation set needs at least one option");
    s.done();
    sets.push_back(set);
  }
  return sets;
}

}  // namespace

Sweep expand_sweep_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  // A fresh tree of the text with the overrides applied.
  const auto load = [&] {
    YAML::Node root = yaml::load_string(text, name);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    apply_overrides(root, overrides);
    return root;
  };
  // The config without its sweep section, and that section.
  const auto split = [](YAML::Node root) {
    const YAML::Node& view = root;  // const: operator[] must not add the key
    YAML::Node section = root.IsMap() && view["sweep"] ? view["sweep"] : YAML::Node(YAML::NodeType::Map);
    if (root.IsMap()) root.remove("sweep");
    return std::pair{root, section};
  };
  const YAML::Node root = load();
  Reader top(root, name);
  Reader sweep = top.map("sweep");
  // The goals are the limb's: one angle per link, grid keys its link names.
  const sim::LimbDescription* limb = nullptr;
  try {
    limb = sim::find_limb(limb_of_tree(root, name));
  } catch (const std::exception&) {
    limb = nullptr;  // the base config's read names the problem with its line
  }
  if (limb == nullptr) read_config_node(split(load()).first, name, /*check_movement=*/false);
  if (limb == nullptr) limb = &sim::right_leg();
  std::vector<Goal> goals = read_goals(sweep, *limb);
  const std::vector<VariationSet> sets = read_variations(sweep);
  // group_by: one name or a list of them; a trial's group is its goal's
  // and/or options' names, in that order, joined by '-'.
  std::vector<std::string> group_keys = {"goal"};
  if (const YAML::Node g = sweep.raw("group_by"); g && g.IsSequence()) {
    group_keys.clear();
    std::set<std::string> seen;
    for (const auto& item : g) {
      if (!item.IsScalar() || item.Scalar() == "none")
        sweep.fail_node(item, "group_by", "a list of goal and variation set names");
      if (!seen.insert(item.Scalar()).second) sweep.fail_node(item, "group_by", "'" + item.Scalar() + "' is listed twice");
      group_keys.push_back(item.Scalar());
    }
    if (group_keys.empty()) sweep.fail("group_by", "an empty list: use none");
  } else if (g) {
    if (!g.IsScalar()) sweep.fail("group_by", "must be goal, none, a variation set's name or a list of them");
    group_keys = {g.Scalar()};
    if (g.Scalar() == "none") group_keys.clear();
  }
  std::vector<int> group_sets;  // -1: the goal
  for (const std::string& key : group_keys) {
    int index = key == "goal" ? -1 : -2;
    for (std::size_t k = 0; k < sets.size(); ++k)
      if (sets[k].name == key) index = static_cast<int>(k);
    if (index == -2) sweep.fail("group_by", "'" + key + "' is not goal, none, or the name of a variation set");
    group_sets.push_back(index);
  }
  std::string group_by;
  for (const std::string& key : group_keys) group_by += (group_by.empty() ? "" : ",") + key;
  if (group_by.empty()) group_by = "none";
  sweep.done();

  Sweep out;
  for (const auto& s : sets) out.set_names.push_back(s.name);
  out.group_by = group_by;
  // The base config must be valid by itself (the sweep section aside).
  // Its own goal need not be a movement: the sweep's goals replace it.
  const Config base_config = read_config_node(split(load()).first, name, /*check_movement=*/false);
  out.link_names = limb_description(base_config).link_names();
  if (goals.empty()) {
    // The base's own goal is the sweep's: refused, with its line, if it would not move the leg.
    if (!movement_problem(base_config.protocol).empty()) read_config_node(split(load()).first, name);
    goals.push_back({goal_label(base_config.protocol.goal, out.link_names), base_config.protocol.goal});
  }
  double count = static_cast<double>(goals.size());
  for (const auto& s : sets) count *= static_cast<double>(s.options.size());
  if (count > kMaxTrials)
    throw yaml::ConfigError(yaml::location(sweep.node(), name) + ": sweep: expands into " + count_text(count) +
                            " trials; at most " + count_text(kMaxTrials) + " are allowed");

  // Trials start from a YAML::Clone of the base config: cheap, but every
  // cloned node says line 1, column 1. A trial that fails is built again from
  // a parse of its own, so that its error points into the file. (Parsing for
  // every trial costs text size x trials: minutes for a large grid.)
  const YAML::Node base_template = split(load()).first;
  const YAML::Node section = root.IsMap() && root["sweep"] ? root["sweep"] : YAML::Node(YAML::NodeType::Map);
  const auto build = [&](const Goal& g, const std::vector<int>& choice, bool exact) {
    YAML::Node trial_root, trial_section = section;
    if (exact) std::tie(trial_root, trial_section) = split(load());
    else trial_root = YAML::Clone(base_template);
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const Option& o = sets[k].options[choice[k]];
      const YAML::Node& view = trial_section;  // const: operator[] must not add keys
      const YAML::Node set_map = view["variations"][o.set_index]["options"][o.option_index]["set"];
      if (!set_map.IsDefined() || !set_map.IsMap()) continue;  // IsMap() throws on an absent key
      for (const auto& kv : set_map)
        // Shared sweep nodes are cloned: a later override may write into them.
        set_override(trial_root, kv.first.Scalar(), exact ? kv.second : YAML::Clone(kv.second),
                     yaml::location(kv.first, name) + ": " + o.set + "." + kv.first.Scalar());
    }
    // After the variations: an option that sets all of `protocol` must not
    // take the trial back to the base config's goal under this goal's name.
    std::string goal = "protocol.goal=[";
    for (std::size_t k = 0; k < g.q.size(); ++k) goal += (k ? ", " : "") + format_number(g.q[k]);
    apply_override(trial_root, goal + "]");
    return trial_root;
  };

  std::set<std::string> ids;
  std::string everything;
  std::vector<int> choice(sets.size(), 0);
  for (const Goal& g : goals) {
    std::fill(choice.begin(), choice.end(), 0);
    // The next combination of options (last set fastest); false after the last.
    const auto next_choice = [&] {
      int k = static_cast<int>(sets.size()) - 1;
      while (k >= 0 && ++choice[k] == static_cast<int>(sets[k].options.size())) choice[k--] = 0;
      return k >= 0;
    };
    for (;;) {
      TrialSpec t;
      t.index = static_cast<int>(out.trials.size());
      t.goal_name = g.name;
      t.goal = g.q;
      t.id = g.name;
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const Option& o = sets[k].options[choice[k]];
        t.labels.push_back(o.name);
        t.id += "-" + o.name;
      }
      // Goal names are unique and so are option names in a set, but names
      // may contain '-': "a-b" + "c" and "a" + "b-c" are one id.
      if (!ids.insert(t.id).second)
        throw yaml::ConfigError(yaml::location(sweep.node(), name) + ": sweep: trial id '" + t.id +
                                "' occurs twice (names joined by '-')");
      // An id names folders and lock files (with a scratch suffix of up to
      // 50 characters): keep it well inside the file system's 255 bytes.
      if (!valid_id_part(t.id))  // its parts are checked; this is the last word before it names a folder
        throw yaml::ConfigError(yaml::location(sweep.node(), name) + ": sweep: trial id " + not_a_file_name(t.id));
      if (t.id.size() > kMaxTrialIdLength)
        throw yaml::ConfigError(name + ": sweep: trial id '" + t.id.substr(0, 40) + "...' has " + std::to_string(t.id.size()) +
                                " characters, more than " + std::to_string(kMaxTrialIdLength) + ": shorten the goal or option names");
      try {
        t.config = read_config_node(build(g, choice, false), name, /*check_movement=*/false);
      } catch (const yaml::ConfigError& quick) {
        try {
          read_config_node(build(g, choice, true), name, false);
        } catch (const yaml::ConfigError& e) {
          throw yaml::ConfigError(std::string(e.what()) + " (in sweep trial " + t.id + ")");
        }
        throw std::logic_error(std::string("sweep: a cloned trial failed where its own parse did not: ") + quick.what());
      }
      // A trial that would not move the leg (its goal at its own start, T = 0):
      // a grid leaves it out, as it leaves out hyperextended knees; a goal
      // named in the list is an error.
      const std::string no_movement = movement_problem(t.config.protocol);
      if (!no_movement.empty() && g.from_grid) {
        ids.erase(t.id);
        if (!next_choice()) break;
        continue;
      }
      if (!no_movement.empty())
        throw yaml::ConfigError(name + ": protocol.goal: " + no_movement + " (in sweep trial " + t.id + ")");
      t.config_text = dump_config(t.config);
      try {
        t.hash = hash_text(config_identity(t.config));
      } catch (const std::runtime_error& e) {
        throw yaml::ConfigError(name + ": scene.model: " + e.what() + " (in sweep trial " + t.id + ")");
      }
      for (const int k : group_sets)
        t.group += (t.group.empty() ? "" : "-") + (k < 0 ? g.name : t.labels[static_cast<std::size_t>(k)]);
      everything += t.id + "\n" + t.hash + "\n";
      out.trials.push_back(std::move(t));
      if (!next_choice()) break;
    }
  }
  if (out.trials.empty())
    throw yaml::ConfigError(yaml::location(sweep.node(), name) + ": sweep: no trial moves the " + limb->noun + " (every goal of the "
                            "grid is at its trial's start pose)");
  YAML::Emitter e;
  e << (root.IsMap() && root["sweep"] ? root["sweep"] : YAML::Node(YAML::NodeType::Map));
  out.resolved = "# limbmpc resolved config: the base config with every default, then the sweep section.\n" +
                 dump_base_config(base_config) + "sweep:\n";
  std::istringstream lines(e.c_str());
  for (std::string line; std::getline(lines, line);) out.resolved += "  " + line + "\n";
  out.hash = hash_text(everything);
  return out;
}

Sweep expand_sweep(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw yaml::ConfigError(path + ": cannot open config file");
  std::stringstream text;
  text << in.rdbuf();
  return expand_sweep_text(text.str(), path, overrides);
}

}  // namespace limbmpc::experiment
