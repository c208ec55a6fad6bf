// A run folder that several processes share, crashed and stale trials,
// scenes per trial, MuJoCo errors and write failures inside a sweep.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "common/atomic_file.hpp"
#include "common/file_lock.hpp"
#include "common/json.hpp"
#include "support/run_command.hpp"

namespace limbmpc::experiment {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_limbmpc;
using testing::TempDir;
using testing::write_text;

// Four short trials.
const char* kShort = R"(protocol: {hold_time: 0.5, settle_time: 0.5, cap_factor: 4}
sweep:
  goals:
    - {name: a, q: [0.26, -0.04]}
    - {name: b, q: [0.24, -0.14]}
  variations:
    - name: k
      options:
        - {name: k1000}
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[1].stiffness": 2000}
  group_by: k
)";

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Lines of a sweep's log that report a trial this process ran.
int trials_run(const std::string& log) {
  static const std::regex ran(R"(\] [^ :]+: (success|failed|CRASHED))");
  return static_cast<int>(std::distance(std::sregex_iterator(log.begin(), log.end(), ran), std::sregex_iterator()));
}

int csv_rows(const fs::path& csv) {
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines - 1;
}

// One short trial.
const char* kOne = "protocol: {hold_time: 0.5, settle_time: 0.5, cap_factor: 4}\nsweep: {goals: [{name: a, q: [0.26, -0.04]}]}\n";

// The window of an opening process between its exclusive lock (deciding,
// writing config.yaml) and its shared one (running): flock converts by
// dropping one lock and taking the other, and a --resume --allow-changed
// that came in between rewrote config.yaml under the live run. Opening is
// serialised by .locks/open, held until the shared lock is; this test holds
// it as a process in that window would.
TEST(RunFolder, AnOpeningProcessBetweenItsLocksIsNotOvertaken) {
  TempDir dir;
  write_text(dir / "s.yaml", kOne);
  const fs::path out = dir / "out";
  ASSERT_EQ(run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(out)).exit_code, 0);
  const std::string config = read_text(out / "config.yaml");
  write_text(dir / "changed.yaml", std::string(kOne).replace(std::string(kOne).find("0.26"), 4, "0.27"));

  std::optional<FileLock> gate = FileLock::lock(out / ".locks" / "open", FileLock::Mode::exclusive);
  testing::CommandResult rival;
  std::thread t([&] {
    rival = run_limbmpc("run " + quoted(dir / "changed.yaml") + " --resume --allow-changed --out " + quoted(out));
  });
  bool rewritten = false;
  for (int k = 0; k < 30 && !rewritten; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    rewritten = read_text(out / "config.yaml") != config;
  }
  EXPECT_FALSE(rewritten) << "config.yaml was rewritten while another process was opening the folder";
  // The opener now holds its shared lock, and lets the next one in.
  const FileLock running = FileLock::lock(out / ".locks" / "folder", FileLock::Mode::shared);
  gate.reset();
  t.join();
  EXPECT_EQ(rival.exit_code, 2) << rival.err;
  EXPECT_NE(rival.err.find("another limbmpc process is running a different sweep here"), std::string::npos)
      << rival.err;
  EXPECT_EQ(read_text(out / "config.yaml"), config);
}

// Temporary names carry the host as well as the pid: processes on two
// hosts of a cluster sharing the folder can have one pid.
TEST(AtomicFile, ATemporaryNameOfTheSamePidOnAnotherHostDoesNotCollide) {
  TempDir dir;
  const fs::path target = dir / "config.yaml";
  // What "<target>.tmp<pid>" of another host's process would look like to
  // us (a folder, so that opening it for writing fails).
  fs::create_directories(target.string() + ".tmp" + std::to_string(::getpid()));
  write_file_atomically(target, "a: 1\n");
  EXPECT_EQ(read_text(target), "a: 1\n");
  char host[256] = "";
  ASSERT_EQ(gethostname(host, sizeof host - 1), 0);
  int temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().find(".tmp") != std::string::npos) ++temporaries;
  EXPECT_EQ(temporaries, 1);  // only the other one's
}

// "1x/4" used to be read as 1/4 (std::stoi stops at the x).
TEST(RunFolder, AShardThatIsNotTwoWholeNumbersIsBadInputAndWritesNothing) {
  TempDir dir;
  write_text(dir / "s.yaml", kOne);
  for (const char* shard : {"1x/4", "1/4x", "/4", "1/", " 1/4", "1/+4", "0x1/4"}) {
    const auto r = run_limbmpc("run " + quoted(dir / "s.yaml") + " --shard '" + shard + "' --out " + quoted(dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << shard << "\n" << r.err;
    EXPECT_NE(r.err.find("--shard takes K/N"), std::string::npos) << shard << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << shard;
  }
}

// --out naming a file used to end in a raw filesystem error and exit 1.
TEST(RunFolder, AnOutThatIsAFileIsBadInputAndWritesNothing) {
  TempDir dir;
  write_text(dir / "s.yaml", kOne);
  write_text(dir / "taken", "mine\n");
  for (const fs::path& out : {dir / "taken", dir / "taken" / "sub"}) {
    const auto r = run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << out << "\n" << r.err;
    EXPECT_NE(r.err.find("--out " + out.string() + ": " + (dir / "taken").string() + " is a file, not a folder"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_text(dir / "taken"), "mine\n");
  }
  // `limbmpc trial` refuses it before the trial runs, not after.
  const auto trial = run_limbmpc("trial --set protocol.hold_time=0.5 --out " + quoted(dir / "taken"));
  EXPECT_EQ(trial.exit_code, 2) << trial.err;
  EXPECT_NE(trial.err.find((dir / "taken").string() + " is a file, not a folder"), std::string::npos) << trial.err;
  EXPECT_EQ(read_text(dir / "taken"), "mine\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);  // s.yaml, taken
}

// A missing wall_time.json leaves the timing cell empty (a trial written by
// `limbmpc trial`); one that is there but unreadable is an error to report.
TEST(RunFolder, AnUnreadableWallTimeIsReportedNotSwallowed) {
  TempDir dir;
  write_text(dir / "s.yaml", kOne);
  ASSERT_EQ(run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(dir / "out")).exit_code, 0);
  const fs::path wall = dir / "out" / "trials" / "a" / "wall_time.json";
  ASSERT_TRUE(fs::exists(wall));
  const auto clean = run_limbmpc("report " + quoted(dir / "out"));
  EXPECT_EQ(clean.exit_code, 0) << clean.err;
  EXPECT_EQ(clean.err.find("wall_time.json"), std::string::npos) << clean.err;
  write_text(wall, "{\"wall_seconds\": ");
  const auto broken = run_limbmpc("report " + quoted(dir / "out"));
  EXPECT_EQ(broken.exit_code, 0) << broken.err;  // the tables do not need it
  EXPECT_NE(broken.err.find(wall.string()), std::string::npos) << broken.err;
  const Json report = read_json_file(dir / "out" / "report.json");
  ASSERT_TRUE(report.contains("unreadable_wall_times")) << report.dump();
  EXPECT_EQ(report["unreadable_wall_times"].size(), 1u);
  fs::remove(wall);
  const auto missing = run_limbmpc("report " + quoted(dir / "out"));
  EXPECT_EQ(missing.err.find("wall_time.json"), std::string::npos) << missing.err;
}

TEST(RunFolder, TwoProcessesStartedAtOnceShareTheTrialsAndRunNoneTwice) {
  TempDir dir;
  write_text(dir / "s.yaml", kShort);
  const fs::path out = dir / "out";
  // --resume on both, so that whichever comes second joins (or, should the
  // first be done already, keeps) rather than being refused.
  std::string run = "'";
  run += testing::limbmpc_binary();
  run += "' run " + quoted(dir / "s.yaml") + " --jobs 1 --resume --out " + quoted(out);
  write_text(dir / "both.sh", run + " 2>" + quoted(dir / "e1") + " &\np1=$!\n" + run + " 2>" + quoted(dir / "e2") +
                                   " &\np2=$!\nwait $p1; r1=$?\nwait $p2; r2=$?\nexit $((r1 + r2))\n");
  const int status = std::system(("bash " + quoted(dir / "both.sh")).c_str());
  const std::string e1 = read_text(dir / "e1"), e2 = read_text(dir / "e2");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << e1 << e2;
  // Every trial ran exactly once, in one process or the other.
  EXPECT_EQ(trials_run(e1) + trials_run(e2), 4) << e1 << "----\n" << e2;
  EXPECT_EQ(csv_rows(out / "summary.csv"), 4);
  for (const char* id : {"a-k1000", "a-k2000", "b-k1000", "b-k2000"})
    EXPECT_TRUE(fs::exists(out / "trials" / id / "summary.json")) << id;
  int process_files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "processes")) ++process_files;
  EXPECT_EQ(process_files, 2);
}

TEST(RunFolder, AnIdleRunNeedsResumeAndResumeRerunsCrashedTrials) {
  TempDir dir;
  // A thigh the config says is 2 m long with a paddle 1.9 m along it: a
  // valid config (the controller's model), but the placement finds no leg
  // surface there in the MuJoCo scene and throws when the trial builds it.
  write_text(dir / "c.yaml", std::string(kShort).substr(0, std::string(kShort).find("sweep:")) +
                                 "sweep:\n  variations:\n    - name: pose\n      options:\n        - {name: ok}\n"
                                 "        - {name: folded, set: {leg.links: [{name: thigh, length: 2.0, mass: 12.3}, "
                                 "{name: shank, length: 0.41402, mass: 4.95}], paddles: [{link: thigh, distance: 1.9}, "
                                 "{link: shank, distance: 0.198}]}}\n");
  const std::string args = "run " + quoted(dir / "c.yaml") + " --out " + quoted(dir / "out");
  const auto first = run_limbmpc(args);
  EXPECT_EQ(first.exit_code, 1) << first.err;
  const auto refused = run_limbmpc(args);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("pass --resume"), std::string::npos) << refused.err;
  const auto resumed = run_limbmpc(args + " --resume");
  // The finished trial is kept, the crashed one runs again (and crashes again).
  EXPECT_NE(resumed.err.find("ok: kept"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("folded: CRASHED"), std::string::npos) << resumed.err;
  EXPECT_EQ(trials_run(resumed.err), 1);
  EXPECT_EQ(resumed.exit_code, 1) << "a crashed row in summary.csv must fail the run";
  const Json report = read_json_file(dir / "out" / "report.json");
  EXPECT_EQ(report["crashed"], 1);
}

TEST(RunFolder, TrialsTheSweepNoLongerHasAreStaleNotReported) {
  TempDir dir;
  write_text(dir / "s.yaml", kShort);
  const fs::path out = dir / "out";
  ASSERT_EQ(run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(out)).exit_code, 0);
  // The same sweep without the k2000 option.
  std::string fewer = kShort;
  fewer.replace(fewer.find("        - name: k2000"), std::string::npos, "  group_by: k\n");
  write_text(dir / "fewer.yaml", fewer);
  const auto r = run_limbmpc("run " + quoted(dir / "fewer.yaml") + " --resume --allow-changed --out " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(trials_run(r.err), 0) << "the remaining trials are unchanged: " << r.err;
  const std::string summary = read_text(out / "summary.csv");
  EXPECT_EQ(csv_rows(out / "summary.csv"), 2) << summary;
  EXPECT_EQ(summary.find("k2000"), std::string::npos) << summary;
  EXPECT_EQ(read_text(out / "table.md").find("k2000"), std::string::npos);
  const std::string stale = read_text(out / "stale.csv");
  EXPECT_NE(stale.find("a-k2000,not a trial of the sweep"), std::string::npos) << stale;
  EXPECT_NE(stale.find("b-k2000,not a trial of the sweep"), std::string::npos) << stale;
  EXPECT_EQ(read_json_file(out / "report.json")["stale_folders"], 2);
  EXPECT_NE(r.err.find("2 stale trial folder(s)"), std::string::npos) << r.err;
}

TEST(RunFolder, AReportOfTrialsFromTwoBuildsSaysSo) {
  TempDir dir;
  write_text(dir / "s.yaml", kShort);
  const fs::path out = dir / "out";
  ASSERT_EQ(run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(out)).exit_code, 0);
  const Json one = read_json_file(out / "trials" / "a-k1000" / "summary.json");
  EXPECT_EQ(one["git_commit"].get<std::string>().size(), 40u) << "each trial records the commit that ran it";
  EXPECT_FALSE(read_json_file(out / "report.json")["mixed_commits"].get<bool>());
  // A trial from another build, as after resuming with a newer binary.
  Json other = read_json_file(out / "trials" / "b-k2000" / "summary.json");
  other["git_commit"] = "0123456789abcdef0123456789abcdef01234567";
  other["git_dirty"] = false;
  write_text(out / "trials" / "b-k2000" / "summary.json", json_text(other));
  const auto r = run_limbmpc("report " + quoted(out));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("WARNING: the rows come from 2 builds"), std::string::npos) << r.err;
  const Json report = read_json_file(out / "report.json");
  EXPECT_TRUE(report["mixed_commits"].get<bool>());
  EXPECT_EQ(report["commits"].size(), 2u);
  EXPECT_NE(read_text(out / "table.md").find("Warning: these rows come from 2 builds"), std::string::npos);
  EXPECT_NE(read_text(out / "summary.csv").find(",0123456789abcdef0123456789abcdef01234567,"), std::string::npos);
}

// The shipped scene with its <size> element replaced.
void write_scene(const fs::path& path, const std::string& size_element) {
  std::string xml = read_text(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  const std::string shipped = "<size njmax=\"500\" nconmax=\"200\"/>";
  const auto at = xml.find(shipped);
  ASSERT_NE(at, std::string::npos) << "the scene's <size> element changed: update this test";
  xml.replace(at, shipped.size(), size_element);
  write_text(path, xml);
}

TEST(RunFolder, EachTrialUsesItsOwnSceneAndMujocoTroubleIsThatTrialsResult) {
  TempDir dir;
  // A constraint buffer too small for the paddles' contacts (a warning), and
  // a stack too small for them (a MuJoCo error).
  write_scene(dir / "small_njmax.xml", "<size njmax=\"4\" nconmax=\"200\"/>");
  write_scene(dir / "small_stack.xml", "<size njmax=\"500\" nconmax=\"200\" nstack=\"1000\"/>");
  write_text(dir / "s.yaml", R"(protocol: {hold_time: 0.5, settle_time: 0.5, goal: [0.26, -0.04]}
sweep:
  variations:
    - name: scene
      options:
        - {name: njmax, set: {scene.model: small_njmax.xml}}
        - {name: stack, set: {scene.model: small_stack.xml}}
)");
  const auto r = run_limbmpc("run " + quoted(dir / "s.yaml") + " --out " + quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const Json njmax = read_json_file(dir / "out" / "trials" / "t0.26_s-0.04-njmax" / "summary.json");
  const Json stack = read_json_file(dir / "out" / "trials" / "t0.26_s-0.04-stack" / "summary.json");
  EXPECT_FALSE(njmax["crashed"].get<bool>());
  EXPECT_NE(njmax["failure"].get<std::string>().find("constraint buffer full"), std::string::npos) << njmax.dump();
  EXPECT_TRUE(stack["crashed"].get<bool>());
  EXPECT_NE(stack["error"].get<std::string>().find("MuJoCo error: Stack overflow"), std::string::npos) << stack.dump();
  EXPECT_FALSE(fs::exists(dir / "out" / "MUJOCO_LOG.TXT"));
}

TEST(RunFolder, ARunResumesFromAnotherLocationWithItsSceneBesideTheConfig) {
  TempDir dir;
  fs::create_directories(dir / "a");
  fs::copy_file(LIMBMPC_SOURCE_DIR "/models/supine_human.xml", dir / "a" / "scene.xml");
  write_text(dir / "a" / "s.yaml",
             "scene: {model: scene.xml}\nprotocol: {hold_time: 0.5, settle_time: 0.5, goal: [0.26, -0.04]}\n");
  ASSERT_EQ(run_limbmpc("run " + quoted(dir / "a" / "s.yaml") + " --out " + quoted(dir / "a" / "out")).exit_code, 0);
  fs::rename(dir / "a", dir / "b");  // the checkout moved
  const auto moved = run_limbmpc("run " + quoted(dir / "b" / "s.yaml") + " --resume --out " + quoted(dir / "b" / "out"));
  EXPECT_EQ(moved.exit_code, 0) << moved.err;
  EXPECT_NE(moved.err.find(": kept"), std::string::npos) << moved.err;
  EXPECT_EQ(trials_run(moved.err), 0) << moved.err;
  // Editing the scene file is a change of every trial that uses it.
  std::ofstream(dir / "b" / "scene.xml", std::ios::app) << "<!-- edited -->\n";
  const auto edited = run_limbmpc("run " + quoted(dir / "b" / "s.yaml") + " --resume --out " + quoted(dir / "b" / "out"));
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.err.find("config changed"), std::string::npos) << edited.err;
}

TEST(RunFolder, ATrialThatCannotBeWrittenIsRecordedAndTheSweepEnds) {
  // The run folder on a 64 KiB tmpfs, in a user and mount namespace of its
  // own (no root needed): the disk fills up partway through the sweep.
  TempDir dir;
  write_text(dir / "s.yaml", kShort);
  fs::create_directories(dir / "small");
  std::string script = "mount -t tmpfs -o size=64k tmpfs " + quoted(dir / "small") + " || exit 77\n'";
  script += testing::limbmpc_binary();
  write_text(dir / "inner.sh", script + "' run " + quoted(dir / "s.yaml") + " --jobs 1 --out " +
                                    quoted(dir / "small" / "out") + " 2>" + quoted(dir / "log") + "\nr=$?\ncp -r " +
                                    quoted(dir / "small" / "out") + " " + quoted(dir / "copy") + "\nexit $r\n");
  const int status =
      std::system(("unshare --user --map-root-user --mount bash " + quoted(dir / "inner.sh") + " 2>/dev/null").c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a tmpfs in a user namespace here";
  const std::string log = read_text(dir / "log");
  ASSERT_TRUE(WIFEXITED(status)) << "the sweep died of a signal:\n" << log;
  EXPECT_EQ(WEXITSTATUS(status), 1) << log << read_text(dir / "copy" / "report.json");
  EXPECT_NE(log.find("could not write"), std::string::npos) << log;
  // What was published is whole.
  int whole = 0;
  for (const auto& e : fs::directory_iterator(dir / "copy" / "trials")) {
    const std::string name = e.path().filename().string();
    if (name.find(".partial-") != std::string::npos) continue;
    EXPECT_NO_THROW(read_json_file(e.path() / "summary.json")) << name;
    ++whole;
  }
  EXPECT_LT(whole, 4);
}

}  // namespace
}  // namespace limbmpc::experiment
