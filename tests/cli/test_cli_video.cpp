// `limbmpc video`, `trial --video` and `filmstrip` on a small stored trial:
// what a browser gets (container, codec, pixel format, frame count,
// duration, frames that change) and refusals that write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "support/media.hpp"
#include "support/run_command.hpp"

namespace limbmpc {
namespace {

namespace fs = std::filesystem;
using testing::run_limbmpc;

// The trial every test here looks at: made by the ctest fixture
// VideoFixture.Trial, or here when the binary is run alone.
const fs::path& trial() {
  static const fs::path dir = [] {
    const fs::path d = LIMBMPC_VIDEO_TRIAL;
    if (!fs::exists(d / "summary.json")) {
      const auto r = run_limbmpc(std::string("trial ") + LIMBMPC_VIDEO_TRIAL_ARGS + " --out '" + d.string() + "'");
      if (r.exit_code != 0) throw std::runtime_error("cannot make the fixture trial: " + r.err);
    }
    return d;
  }();
  return dir;
}

double simulated_time(const fs::path& dir) {
  return read_json_file(dir / "summary.json")["simulated_time"].get<double>();
}

std::string quoted(const fs::path& p) {
  // Appends, not "'" + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

// A copy of the fixture trial to spoil.
fs::path copy_of_trial(const testing::TempDir& tmp) {
  const fs::path to = tmp / "trial";
  fs::copy(trial(), to);
  return to;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(CliVideo, IsH264Yuv420pMp4WithAFrameForEveryFrameTimeThatChanges) {
  testing::TempDir tmp;
  const fs::path out = tmp / "trial.mp4";
  const auto r = run_limbmpc("video " + quoted(trial()) + " --out " + quoted(out) +
                             " --fps 10 --width 320 --height 180 --timing " + quoted(tmp / "timing.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json probe = testing::ffprobe(out);
  const Json& s = probe["streams"][0];
  EXPECT_NE(probe["format"]["format_name"].get<std::string>().find("mp4"), std::string::npos);
  EXPECT_EQ(s["codec_name"], "h264");
  EXPECT_EQ(s["pix_fmt"], "yuv420p");
  EXPECT_EQ(s["width"], 320);
  EXPECT_EQ(s["height"], 180);
  EXPECT_EQ(s["r_frame_rate"], "10/1");
  const double t = simulated_time(trial());
  const long frames = std::stol(s["nb_read_frames"].get<std::string>());
  EXPECT_EQ(frames, std::lround(t * 10));
  EXPECT_NEAR(std::stod(probe["format"]["duration"].get<std::string>()), t, 0.1);  // one frame
  // No temporary file left beside it; the timing adds up.
  EXPECT_EQ(entries(tmp.path()), 2u);
  const Json timing = read_json_file(tmp / "timing.json");
  EXPECT_EQ(timing["frames"].get<long>(), frames);
  EXPECT_GT(timing["render_seconds"].get<double>(), 0.0);

  // Frames change over time: the caption every frame, the leg between the
  // start and the goal.
  const auto grey = testing::grey_frames(out, 160, 90);
  ASSERT_EQ(static_cast<long>(grey.size()), frames);
  int changed = 0;
  for (std::size_t k = 1; k < grey.size(); ++k) changed += grey[k] != grey[k - 1];
  EXPECT_GE(changed, 0.9 * (frames - 1));
  const double goal = read_json_file(trial() / "summary.json")["time_to_goal"].get<double>();
  const auto& first = grey.front();
  const auto& at_goal = grey[static_cast<std::size_t>(std::lround(goal * 10))];
  int moved = 0;  // pixels (outside the caption, the top third) that changed clearly
  for (std::size_t i = first.size() / 3; i < first.size(); ++i) moved += std::abs(first[i] - at_goal[i]) > 24;
  EXPECT_GT(moved, 50) << "the leg did not move between the start and the goal";
}

TEST(CliVideo, SpeedAndFrameRateSetTheDuration) {
  testing::TempDir tmp;
  const fs::path out = tmp / "fast.mp4";
  const auto r = run_limbmpc("video " + quoted(trial()) + " --out " + quoted(out) +
                             " --fps 8 --speed 4 --width 160 --height 90 --quality high");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json probe = testing::ffprobe(out);
  const double t = simulated_time(trial());
  EXPECT_EQ(std::stol(probe["streams"][0]["nb_read_frames"].get<std::string>()), std::lround(t * 8 / 4));
  EXPECT_NEAR(std::stod(probe["format"]["duration"].get<std::string>()), t / 4, 1.0 / 8);
}

TEST(CliVideo, RefusesAFolderThatIsNotATrialAndWritesNothing) {
  testing::TempDir tmp;
  fs::create_directories(tmp / "empty");
  const auto r = run_limbmpc("video " + quoted(tmp / "empty") + " --out " + quoted(tmp / "x.mp4"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a finished trial"), std::string::npos) << r.err;
  const auto missing = run_limbmpc("video " + quoted(tmp / "nowhere") + " --out " + quoted(tmp / "x.mp4"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(entries(tmp.path()), 1u);  // just the empty folder
}

TEST(CliVideo, RefusesAStepsCsvEditedByHandAndWritesNothing) {
  testing::TempDir tmp;
  const fs::path t = copy_of_trial(tmp);
  std::string steps = testing::read_text(t / "steps.csv");
  // Line 5's first angle: one digit changed.
  std::size_t at = 0;
  for (int line = 1; line < 5; ++line) at = steps.find('\n', at) + 1;
  at = steps.find(',', steps.find(',', steps.find(',', at) + 1) + 1) + 3;
  steps[at] = steps[at] == '1' ? '2' : '1';
  testing::write_text(t / "steps.csv", steps);
  const auto r = run_limbmpc("video " + quoted(t) + " --out " + quoted(tmp / "x.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("does not match its re-simulation from line 5"), std::string::npos) << r.err;
  const auto strip = run_limbmpc("filmstrip " + quoted(t) + " --out " + quoted(tmp / "x.png"));
  EXPECT_EQ(strip.exit_code, 2) << strip.err;
  EXPECT_EQ(entries(tmp.path()), 1u);  // just the trial
}

TEST(CliVideo, RefusesATrialYamlFromAnotherVersion) {
  testing::TempDir tmp;
  const fs::path t = copy_of_trial(tmp);
  const std::string yaml = testing::read_text(t / "trial.yaml");
  // A key this version does not know.
  testing::write_text(t / "trial.yaml", yaml + "haptics:\n  enabled: true\n");
  auto r = run_limbmpc("video " + quoted(t) + " --out " + quoted(tmp / "x.mp4"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("haptics: unknown key"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another version"), std::string::npos) << r.err;
  // A default that differs: the config no longer hashes to summary.json's.
  std::string changed = yaml;
  changed.replace(changed.find("paddle_hinge_damping: 20"), 24, "paddle_hinge_damping: 40");
  testing::write_text(t / "trial.yaml", changed);
  r = run_limbmpc("video " + quoted(t) + " --out " + quoted(tmp / "x.mp4"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not match summary.json"), std::string::npos) << r.err;
  EXPECT_EQ(entries(tmp.path()), 1u);
}

TEST(CliVideo, BadOptionsExitTwoBeforeAnyWork) {
  testing::TempDir tmp;
  EXPECT_EQ(run_limbmpc("video " + quoted(trial()) + " --out " + quoted(tmp / "x.mp4") + " --width 321").exit_code, 2);
  EXPECT_EQ(run_limbmpc("video " + quoted(trial()) + " --out " + quoted(tmp / "no/x.mp4")).exit_code, 2);
  EXPECT_EQ(run_limbmpc("video " + quoted(trial()) + " --out " + quoted(tmp / "x.mp4") + " --fps 0").exit_code, 2);
  EXPECT_EQ(run_limbmpc("video " + quoted(trial())).exit_code, 2);
  EXPECT_EQ(entries(tmp.path()), 0u);
}

// trial --video renders its own run; the folder it writes replays to a
// video of the same length.
TEST(CliTrial, VideoOptionRendersTheRunAndTheFolderReplays) {
  testing::TempDir tmp;
  const auto r = run_limbmpc("trial --set 'protocol.goal=[0.28,-0.05]' --set protocol.hold_time=1 --out " +
                             quoted(tmp / "t") + " --video " + quoted(tmp / "run.mp4") +
                             " --fps 5 --width 160 --height 90");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "t" / "trial.yaml"));
  const long frames = std::lround(simulated_time(tmp / "t") * 5);
  EXPECT_EQ(std::stol(testing::ffprobe(tmp / "run.mp4")["streams"][0]["nb_read_frames"].get<std::string>()), frames);
  const auto again = run_limbmpc("video " + quoted(tmp / "t") + " --out " + quoted(tmp / "again.mp4") +
                                 " --fps 5 --width 160 --height 90");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(std::stol(testing::ffprobe(tmp / "again.mp4")["streams"][0]["nb_read_frames"].get<std::string>()),
            frames);
}

TEST(CliFilmstrip, FivePanelsThatDiffer) {
  testing::TempDir tmp;
  const fs::path out = tmp / "strip.png";
  const auto r = run_limbmpc("filmstrip " + quoted(trial()) + " --out " + quoted(out) + " --width 200 --height 150");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* moment : {"start", "lift", "goal", "lower", "end"})
    EXPECT_NE(r.err.find(moment), std::string::npos) << r.err;
  const testing::Image png = testing::read_png(out);
  ASSERT_EQ(png.width, 5 * 200 + 4 * 4);
  ASSERT_EQ(png.height, 150);
  // Below the one-line label, each panel against the next.
  for (int k = 0; k + 1 < 5; ++k)
    EXPECT_GT(png.difference(k * 204, (k + 1) * 204, 200, 20, 130), 0.5) << "panels " << k << " and " << k + 1;
  EXPECT_EQ(entries(tmp.path()), 1u);
}

// A trial of a generated body (not the ragdoll's scene file) replays in its
// own generated scene: video, filmstrip and view used to load the ragdoll.
TEST(CliFilmstrip, AGeneratedBodysTrialReplaysInItsOwnScene) {
  testing::TempDir tmp;
  const auto trial_run = run_limbmpc("trial --set human.preset=female_p05 --set human.passive_moments=riener_edrich "
                                     "--set 'protocol.goal=[0.35,0.0]' --set protocol.hold_time=1 --out " +
                                     quoted(tmp / "trial"));
  ASSERT_LE(trial_run.exit_code, 1) << trial_run.err;  // 0 or a failed trial: either is a trial to replay
  const auto r = run_limbmpc("filmstrip " + quoted(tmp / "trial") + " --frames 2 --width 64 --height 48 --quality fast --out " +
                             quoted(tmp / "strip.png"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "strip.png"));
}

TEST(CliFilmstrip, EvenlySpacedFrames) {
  testing::TempDir tmp;
  const auto r = run_limbmpc("filmstrip " + quoted(trial()) + " --out " + quoted(tmp / "s.png") +
                             " --frames 3 --width 64 --height 48 --quality fast --view body");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::read_png(tmp / "s.png").width, 3 * 64 + 2 * 4);
}

}  // namespace
}  // namespace limbmpc
