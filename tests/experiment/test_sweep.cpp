// Sweeps: expansion, validation, parallel determinism, resume after a kill,
// shards merged by `limbmpc report`, crashes recorded as results.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "common/yaml_reader.hpp"
#include "experiment/sweep/sweep.hpp"
#include "support/run_command.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_limbmpc;
using testing::TempDir;
using testing::write_text;

// Short trials: small goals, 1 s holds.
const char* kSweep = R"(protocol: {hold_time: 1.0, settle_time: 0.5, cap_factor: 4}
sweep:
  goals:
    - {name: a, q: [0.26, -0.04]}
    - [0.24, -0.16]
  variations:
    - name: k
      options:
        - {name: k1000}
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[1].stiffness": 2000}
    - name: mass
      options:
        - {name: m100}
        - {name: m115, set: {model.mass_scale: 1.15}}
  group_by: k
)";

TEST(Sweep, ExpandsIntoStableReadableIds) {
  const Sweep s = expand_sweep_text(kSweep, "s.yaml", {});
  ASSERT_EQ(s.trials.size(), 8u);
  EXPECT_EQ(s.trials[0].id, "a-k1000-m100");
  EXPECT_EQ(s.trials[1].id, "a-k1000-m115");
  EXPECT_EQ(s.trials[2].id, "a-k2000-m100");
  EXPECT_EQ(s.trials[4].id, "t0.24_s-0.16-k1000-m100");
  EXPECT_EQ(s.trials[2].group, "k2000");
  EXPECT_DOUBLE_EQ(s.trials[3].config.paddles[1].stiffness, 2000.0);
  EXPECT_DOUBLE_EQ(s.trials[3].config.model.mass_scale, 1.15);
  EXPECT_DOUBLE_EQ(s.trials[4].config.protocol.goal[1], -0.16);
  // Same text, same ids and hashes; any change of a trial's config changes its hash.
  const Sweep again = expand_sweep_text(kSweep, "s.yaml", {});
  for (std::size_t i = 0; i < s.trials.size(); ++i) EXPECT_EQ(s.trials[i].hash, again.trials[i].hash);
  EXPECT_EQ(s.hash, again.hash);
  const Sweep changed = expand_sweep_text(kSweep, "s.yaml", {"metrics.max_slip=0.02"});
  EXPECT_NE(changed.trials[0].hash, s.trials[0].hash);
  EXPECT_NE(changed.hash, s.hash);
}

// The resolved config.yaml of a run folder expands to the same trials. Options
// that change the person must still change the leg and h(q) derived from it:
// the resolved base used to spell out the ragdoll's leg and h = 0, so a rerun
// from config.yaml gave every body the ragdoll's controller model.
TEST(Sweep, TheResolvedConfigExpandsToTheSameTrialsWhenOptionsChangeThePerson) {
  const Sweep s = expand_sweep(LIMBMPC_SOURCE_DIR "/configs/population_bmi30.yaml", {});
  const Sweep again = expand_sweep_text(s.resolved, "config.yaml", {});
  ASSERT_EQ(again.trials.size(), s.trials.size());
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    EXPECT_EQ(again.trials[i].id, s.trials[i].id);
    EXPECT_EQ(again.trials[i].hash, s.trials[i].hash) << s.trials[i].id;
  }
  EXPECT_EQ(again.hash, s.hash);
  // A leg the config gives is kept as given.
  const Sweep given = expand_sweep_text(
      "leg: {links: [{name: thigh, length: 0.45, mass: 12, radius: 0.06}, {name: shank, length: 0.42, mass: 5, "
      "radius: 0.05}]}\nsweep: {variations: [{name: b, options: [{name: p, set: {human.preset: male_p50}}]}]}\n",
      "g.yaml", {});
  const Sweep given_again = expand_sweep_text(given.resolved, "config.yaml", {});
  EXPECT_EQ(given_again.trials[0].hash, given.trials[0].hash);
  EXPECT_DOUBLE_EQ(given_again.trials[0].config.leg.links[0].length, 0.45);
  // A base body named by its preset stays a preset, so an option's other preset is that body.
  const Sweep bodies = expand_sweep_text(
      "human: {preset: male_p50}\nsweep: {variations: [{name: b, options: [{name: m}, {name: f, set: {human.preset: "
      "female_p50}}]}]}\n",
      "h.yaml", {});
  const Sweep bodies_again = expand_sweep_text(bodies.resolved, "config.yaml", {});
  for (std::size_t i = 0; i < bodies.trials.size(); ++i)
    EXPECT_EQ(bodies_again.trials[i].hash, bodies.trials[i].hash) << bodies.trials[i].id;
  EXPECT_EQ(bodies_again.trials[1].config.human.preset, "female_p50");
}

// group_by a list: the rows of the table are the combinations, e.g. of goal
// and controller, named in the list's order.
TEST(Sweep, GroupByAListJoinsTheNamesInItsOrder) {
  auto groups = [&](const char* group_by) {
    std::string t = kSweep;
    t.replace(t.find("group_by: k"), std::string("group_by: k").size(), std::string("group_by: ") + group_by);
    std::vector<std::string> out;
    for (const auto& trial : expand_sweep_text(t, "g.yaml", {}).trials) out.push_back(trial.group);
    return out;
  };
  const std::vector<std::string> a = groups("[mass, goal]");
  EXPECT_EQ(a[0], "m100-a");
  EXPECT_EQ(a[1], "m115-a");
  EXPECT_EQ(a[4], "m100-t0.24_s-0.16");
  EXPECT_EQ(groups("[goal]")[4], "t0.24_s-0.16");
  EXPECT_EQ(groups("goal")[4], "t0.24_s-0.16");
  EXPECT_EQ(groups("none")[4], "");
  EXPECT_EQ(groups("[goal, k, mass]")[3], "a-k2000-m115");
}

TEST(Sweep, GoalGridKeepsOnlyGoalsThatDoNotHyperextend) {
  const Sweep s = expand_sweep_text("sweep: {goal_grid: {thigh: [0.157, 0.314], shank: [-0.4, 0.0, 0.3]}}\n", "g.yaml", {});
  // shank - thigh <= -0.01: (0.157: -0.4, 0.0), (0.314: -0.4, 0.0, 0.3).
  ASSERT_EQ(s.trials.size(), 5u);
  for (const auto& t : s.trials) EXPECT_LE(t.goal[1] - t.goal[0], -0.01);
  EXPECT_EQ(s.trials[0].group, s.trials[0].goal_name);  // group_by defaults to goal
  // The start pose (0.2, -0.1) is no movement: the grid leaves it out; a
  // goal list that names it is refused, as a config with that goal is.
  const Sweep around = expand_sweep_text("sweep: {goal_grid: {thigh: [0.2, 0.3], shank: [-0.1]}}\n", "g.yaml", {});
  ASSERT_EQ(around.trials.size(), 1u);
  EXPECT_EQ(around.trials[0].goal[0], 0.3);
  EXPECT_THROW(expand_sweep_text("sweep: {goals: [[0.2, -0.1]]}\n", "g.yaml", {}), yaml::ConfigError);
  // Each trial is judged from its own start: a lowering study whose base
  // starts at the default goal is fine, and an option's start moves which
  // grid point is left out.
  EXPECT_EQ(expand_sweep_text("protocol: {start: [0.628, 0.385]}\nsweep: {goals: [[0.2, -0.1]]}\n", "g.yaml", {})
                .trials.size(),
            1u);
  const Sweep moved = expand_sweep_text(
      "sweep:\n  goal_grid: {thigh: [0.2, 0.3], shank: [-0.1, 0.0]}\n  variations:\n    - name: s\n      options:\n"
      "        - {name: a}\n        - {name: b, set: {protocol.start: [0.3, 0.0]}}\n",
      "g.yaml", {});
  std::vector<std::string> ids;
  for (const auto& t : moved.trials) ids.push_back(t.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"t0.2_s-0.1-b", "t0.2_s0-a", "t0.2_s0-b", "t0.3_s-0.1-a", "t0.3_s-0.1-b",
                                           "t0.3_s0-a"}));
  for (std::size_t i = 0; i < moved.trials.size(); ++i) EXPECT_EQ(moved.trials[i].index, static_cast<int>(i));
}

// Names become folder and lock file names (trials/<id>, .locks/<id>.lock):
// "." and ".." passed the character check, and the run then renamed a
// scratch folder onto trials/.. . Every name is refused at its position.
TEST(Sweep, NamesThatAreNotPlainFileNamesAreRefusedWithTheirPosition) {
  const auto error = [](const std::string& text) {
    try {
      expand_sweep_text(text, "n.yaml", {});
    } catch (const yaml::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("sweep:\n  goals: [{name: '..', q: [0.3, 0.1]}]\n"),
            "n.yaml:2:18: sweep.goals[0].name: '..' is not a plain file name: use letters, digits, _ . - + only, "
            "not starting with '.'");
  EXPECT_EQ(error("sweep:\n  goals: [{name: ., q: [0.3, 0.1]}]\n"),
            "n.yaml:2:18: sweep.goals[0].name: '.' is not a plain file name: use letters, digits, _ . - + only, "
            "not starting with '.'");
  const struct {
    const char* text;
    const char* prefix;
  } refused[] = {
      {"sweep:\n  goals: [{name: .hidden, q: [0.3, 0.1]}]\n", "n.yaml:2:18: sweep.goals[0].name: '.hidden'"},
      {"sweep:\n  goals: [{name: '', q: [0.3, 0.1]}]\n", "n.yaml:2:18: sweep.goals[0].name: ''"},
      {"sweep:\n  goals: [{name: a/b, q: [0.3, 0.1]}]\n", "n.yaml:2:18: sweep.goals[0].name: 'a/b'"},
      {"sweep:\n  goals: [{name: \"a\\0b\", q: [0.3, 0.1]}]\n", "n.yaml:2:18: sweep.goals[0].name: 'a\\0b'"},
      {"sweep:\n  variations:\n    - name: k\n      options: [{name: '..'}]\n",
       "n.yaml:4:24: sweep.variations[0].options[0].name: every option needs a name: '..'"},
      {"sweep:\n  variations:\n    - name: '.'\n      options: [{name: a}]\n",
       "n.yaml:3:13: sweep.variations[0].name: every variation set needs a name: '.'"},
  };
  for (const auto& c : refused) EXPECT_EQ(error(c.text).rfind(c.prefix, 0), 0u) << error(c.text);
  // Dots inside a name are fine.
  EXPECT_EQ(error("sweep:\n  goals: [{name: a..b, q: [0.3, 0.1]}]\n  variations: [{name: k, options: [{name: x.}]}]\n"),
            "accepted");
}

TEST(Sweep, BrokenSweepsNameFileLineAndKey) {
  struct Case {
    const char* text;
    const char* expected;
  } cases[] = {
      {"sweep: {goalz: []}\n", "b.yaml:1:9: sweep.goalz: unknown key"},
      {"sweep:\n  goals: [[0.3]]\n", "sweep.goals[0]: expected 2 numbers"},
      {"sweep:\n  variations:\n    - name: k\n      options: [{name: a}, {name: a}]\n", "'a' is used twice"},
      {"sweep: {group_by: colour}\n", "sweep.group_by: 'colour' is not goal, none, or the name of a variation set"},
      {"sweep: {group_by: [goal, goal]}\n", "b.yaml:1:26: sweep.group_by: 'goal' is listed twice"},
      {"sweep: {group_by: []}\n", "sweep.group_by: an empty list: use none"},
      {"sweep: {group_by: [goal, none]}\n", "sweep.group_by: a list of goal and variation set names"},
      {"sweep: {group_by: {a: 1}}\n", "sweep.group_by: must be goal, none, a variation set's name or a list of them"},
      {"sweep:\n  variations:\n    - name: k\n      options:\n        - {name: x, set: {model.mass_scale: -2}}\n",
       "model.mass_scale: must be > 0 (got -2) (in sweep trial"},
      {"sweep:\n  goals: [[0.3, 0.1], [0.3, 0.1]]\n", "occurs twice"},
      {"sweep:\n  variations:\n    - name: k\n      options: []\n", "needs at least one option"},
  };
  for (const Case& c : cases) {
    try {
      expand_sweep_text(c.text, "b.yaml", {});
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const yaml::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << "expected: " << c.expected << "\ngot: " << e.what();
    }
  }
}

// Errors found while expanding point where parse_config would: YAML::Clone
// used to put every base-config error at 1:1, and variations said "--set".
TEST(Sweep, ErrorsPointIntoTheFileAsForOneConfig) {
  const auto error = [](const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      expand_sweep_text(text, "s.yaml", overrides);
    } catch (const yaml::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("protocol:\n  speed: -1\n"), "s.yaml:2:10: protocol.speed: must be > 0 (got -1)");
  EXPECT_EQ(error("protocol: {}\n", {"model.mass_scale=-1"}), "--set: model.mass_scale: must be > 0 (got -1)");
  EXPECT_EQ(error("sweep:\n  variations:\n    - name: k\n      options:\n        - {name: x, set: {model.mass_scale: -2}}\n"),
            "s.yaml:5:45: model.mass_scale: must be > 0 (got -2) (in sweep trial t0.628_s0.385-x)");
  EXPECT_EQ(error("sweep:\n  variations:\n    - name: k\n      options:\n        - {name: x, set: {\"paddles[7].k\": 2}}\n"),
            "s.yaml:5:27: sweep.variations[0].options[0].set.paddles[7].k: index [7] needs that list in the config file itself (in sweep trial t0.628_s0.385-x)");
  EXPECT_EQ(error("sweep:\n  variations:\n    - name: k\n      options:\n        - {name: x, set: {a: 1, a: 2}}\n"),
            "s.yaml:5:33: sweep.variations[0].options[0].set.a: duplicate key");
  // A null goal was read as an empty [thigh, shank] (out of bounds).
  EXPECT_EQ(error("sweep: {goals: [~]}\n"), "s.yaml:1:17: sweep.goals[0]: expected [thigh, shank] or {name, q}");
  EXPECT_EQ(error("sweep:\n  goals: [[0.3, 0.1], [0.3, 0.1]]\n"),
            "s.yaml:2:23: sweep.goals[1]: goal 't0.3_s0.1' occurs twice (goals and goal_grid give each goal once)");
  EXPECT_EQ(error("sweep:\n  goals: [{name: a-b, q: [0.3, 0.1]}, {name: a, q: [0.3, 0.2]}]\n"
                  "  variations: [{name: k, options: [{name: c}, {name: b-c}]}]\n"),
            "s.yaml:2:3: sweep: trial id 'a-b-c' occurs twice (names joined by '-')");
  // Aliases repeat an options list cheaply; the product is refused before it is built.
  std::string sets = "sweep:\n  variations:\n    - {name: s0, options: &o [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}, {name: f}, {name: g}, {name: h}, {name: i}, {name: j}]}\n";
  for (int k = 1; k < 6; ++k) sets += "    - {name: s" + std::to_string(k) + ", options: *o}\n";
  EXPECT_EQ(error(sets), "s.yaml:2:3: sweep: expands into 1000000 trials; at most 100000 are allowed");
}

// An option may replace all of `protocol`; the trial still runs to its goal.
TEST(Sweep, VariationsCannotMoveATrialOffItsGoal) {
  const Sweep s = expand_sweep_text(
      "sweep:\n  goals: [[0.3, 0.1]]\n  variations:\n    - name: p\n      options: [{name: short, set: {protocol: {hold_time: 1}}}]\n",
      "p.yaml", {});
  ASSERT_EQ(s.trials.size(), 1u);
  EXPECT_EQ(s.trials[0].config.protocol.goal, (std::vector<double>{0.3, 0.1}));
  EXPECT_DOUBLE_EQ(s.trials[0].config.protocol.hold_time, 1.0);
  try {
    expand_sweep_text("sweep:\n  variations:\n    - name: g\n      options: [{name: x, set: {protocol.goal: [0.1, 0.2]}}]\n",
                      "p.yaml", {});
    ADD_FAILURE() << "a variation set the goal";
  } catch (const yaml::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.yaml:4:33: sweep.variations[0].options[0].set.protocol.goal: goals are set by sweep.goals and sweep.goal_grid");
  }
}

// A CSV file of plain fields (no quoting) as rows of column -> text.
std::vector<std::map<std::string, std::string>> read_plain_csv(const fs::path& path) {
  std::istringstream in(read_text(path));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out(1);
    for (char c : l) {
      if (c == ',') out.emplace_back();
      else out.back().push_back(c);
    }
    return out;
  };
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST(Run, BadConfigWritesNothingAndExitsTwo) {
  TempDir dir;
  write_text(dir / "bad.yaml", "sweep: {goals: [[0.3, 0.1]], colour: red}\n");
  const auto r = run_limbmpc("run '" + (dir / "bad.yaml").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep.colour: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Run, JobsOneAndTwoGiveByteIdenticalFilesAndShardsMergeToTheSame) {
  TempDir dir;
  write_text(dir / "s.yaml", kSweep);
  const std::string cfg = "'" + (dir / "s.yaml").string() + "'";
  ASSERT_EQ(run_limbmpc("run " + cfg + " --jobs 1 --out '" + (dir / "one").string() + "'").exit_code, 0);
  ASSERT_EQ(run_limbmpc("run " + cfg + " --jobs 2 --out '" + (dir / "two").string() + "'").exit_code, 0);
  for (const char* f : {"summary.csv", "table.csv", "table.md"})
    EXPECT_EQ(read_text(dir / "one" / f), read_text(dir / "two" / f)) << f;
  // Each table row counts and averages its group's rows of summary.csv.
  const auto summary = read_plain_csv(dir / "one" / "summary.csv");
  const auto table = read_plain_csv(dir / "one" / "table.csv");
  ASSERT_EQ(table.size(), 2u);  // group_by: k
  for (const auto& row : table) {
    int trials = 0, successes = 0;
    double time_sum = 0.0;
    for (const auto& trial : summary) {
      if (trial.at("group") != row.at("group")) continue;
      ++trials;
      if (trial.at("success") != "true") continue;
      ++successes;
      time_sum += std::stod(trial.at("time_to_goal"));
    }
    EXPECT_EQ(std::stoi(row.at("trials")), trials) << row.at("group");
    EXPECT_EQ(std::stoi(row.at("successes")), successes) << row.at("group");
    EXPECT_EQ(row.at("unreachable"), "0");
    ASSERT_GT(successes, 0) << row.at("group");
    EXPECT_NEAR(std::stod(row.at("mean_time_to_goal")), time_sum / successes, 1e-9) << row.at("group");
  }
  for (const auto& e : fs::directory_iterator(dir / "one" / "trials")) {
    const std::string id = e.path().filename().string();
    EXPECT_EQ(read_text(e.path() / "steps.csv"), read_text(dir / "two" / "trials" / id / "steps.csv")) << id;
    EXPECT_EQ(read_text(e.path() / "summary.json"), read_text(dir / "two" / "trials" / id / "summary.json")) << id;
  }
  // Three shards, merged.
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(run_limbmpc("run " + cfg + " --jobs 1 --shard " + std::to_string(k) + "/3 --out '" +
                          (dir / ("shard" + std::to_string(k))).string() + "'")
                  .exit_code,
              0);
  const auto merged = run_limbmpc("report '" + (dir / "shard0").string() + "' '" + (dir / "shard1").string() + "' '" +
                                  (dir / "shard2").string() + "' --out '" + (dir / "merged").string() + "'");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const char* f : {"summary.csv", "table.csv", "table.md"})
    EXPECT_EQ(read_text(dir / "one" / f), read_text(dir / "merged" / f)) << f;
  // Resuming an unchanged, finished run reruns nothing; a changed config is refused.
  const auto resumed = run_limbmpc("run " + cfg + " --resume --out '" + (dir / "one").string() + "'");
  EXPECT_EQ(resumed.exit_code, 0);
  EXPECT_NE(resumed.err.find("kept"), std::string::npos);
  EXPECT_EQ(read_text(dir / "one" / "summary.csv"), read_text(dir / "two" / "summary.csv"));
  const auto changed = run_limbmpc("run " + cfg + " --resume --set metrics.max_slip=0.02 --out '" + (dir / "one").string() + "'");
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.err.find("config changed"), std::string::npos) << changed.err;
  const auto again = run_limbmpc("run " + cfg + " --out '" + (dir / "one").string() + "'");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos);
}

TEST(Run, KilledSweepLeavesWholeTrialsAndResumesToTheSameSummary) {
  TempDir dir;
  write_text(dir / "s.yaml", kSweep);
  const std::string out = (dir / "killed").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    execl(LIMBMPC_BINARY, LIMBMPC_BINARY, "run", (dir / "s.yaml").c_str(), "--jobs", "1", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // A trial is written in "<id>.partial-<host>-<pid>" and renamed to "<id>"
  // once whole, so only entries without a scratch mark count as finished.
  const auto is_scratch = [](const fs::path& p) {
    const std::string name = p.filename().string();
    return name.find(".partial-") != std::string::npos || name.find(".replaced-") != std::string::npos;
  };
  // Kill -9 once at least two trials are complete but before the end.
  for (int waited = 0; waited < 600; ++waited) {
    int done = 0;
    std::error_code ec;  // the runner renames entries while we list them
    if (fs::exists(out + "/trials"))
      for (auto it = fs::directory_iterator(out + "/trials", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
        done += !is_scratch(it->path()) && fs::exists(it->path() / "summary.json");
    if (done >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  int whole = 0;
  for (const auto& e : fs::directory_iterator(out + "/trials")) {
    const std::string name = e.path().filename().string();
    if (is_scratch(e.path())) continue;  // an interrupted trial: removed on resume
    EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << name << " is not whole";
    ++whole;
  }
  EXPECT_GE(whole, 2);
  EXPECT_LT(whole, 8);
  const auto resumed = run_limbmpc("run '" + (dir / "s.yaml").string() + "' --jobs 2 --resume --out '" + out + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_EQ(run_limbmpc("run '" + (dir / "s.yaml").string() + "' --jobs 2 --out '" + (dir / "clean").string() + "'").exit_code, 0);
  EXPECT_EQ(read_text(dir / "killed" / "summary.csv"), read_text(dir / "clean" / "summary.csv"));
  for (const auto& e : fs::directory_iterator(out + "/trials"))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos);
}

TEST(Run, ACrashingTrialIsRecordedAndTheSweepGoesOn) {
  TempDir dir;
  // A thigh the config says is 2 m long with a paddle 1.9 m along it: a
  // valid config (the controller's model), but the placement finds no leg
  // surface there in the MuJoCo scene and throws when the trial builds it.
  write_text(dir / "c.yaml", std::string(kSweep).substr(0, std::string(kSweep).find("sweep:")) +
                                 "sweep:\n  variations:\n    - name: pose\n      options:\n        - {name: ok}\n"
                                 "        - {name: folded, set: {leg.links: [{name: thigh, length: 2.0, mass: 12.3}, "
                                 "{name: shank, length: 0.41402, mass: 4.95}], paddles: [{link: thigh, distance: 1.9}, "
                                 "{link: shank, distance: 0.198}]}}\n");
  const auto r = run_limbmpc("run '" + (dir / "c.yaml").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  const std::string summary = read_text(dir / "out" / "summary.csv");
  EXPECT_NE(summary.find("folded,true,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("ok,false,"), std::string::npos) << summary;
  EXPECT_NE(r.err.find("1 crashed"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace limbmpc::experiment
