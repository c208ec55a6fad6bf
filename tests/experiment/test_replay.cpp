// Recording a trial's frames and replaying a stored trial folder.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/config/config_dump.hpp"
#include "experiment/protocol/replay.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "support/run_command.hpp"

namespace limbmpc::experiment {
namespace {

const sim::Scene& scene() {
  static const sim::Scene s = sim::Scene::load(sim::default_scene_path());
  return s;
}

TEST(Replay, FrameCountIsTheNearestWholeNumber) {
  EXPECT_EQ(frame_count(12.334, 1.0 / 30), 370);
  EXPECT_EQ(frame_count(12.37, 0.1), 124);
  EXPECT_EQ(frame_count(0.01, 1.0), 1);     // never none
}

TEST(Replay, TheRecorderKeepsOneStateAtEachFrameTime) {
  const Config config = parse_config("", "<test>", {"protocol.goal=[0.28,-0.05]", "protocol.hold_time=1"});
  FrameRecorder recorder(scene(), 0.25);
  TrialHooks hooks;
  hooks.observer = &recorder;
  const TrialResult result = run_trial(scene(), config, hooks);
  const TrialRecording r = recorder.finish(result.metrics.simulated_time);
  ASSERT_EQ(r.size(), static_cast<std::size_t>(frame_count(result.metrics.simulated_time, 0.25)));
  EXPECT_EQ(r.qpos.size(), r.size() * static_cast<std::size_t>(scene().model()->nq));
  EXPECT_EQ(r.frames.front().phase, Phase::lift);
  EXPECT_EQ(r.frames.back().phase, Phase::hold_start);
  for (std::size_t k = 0; k + 1 < r.size(); ++k)  // within a physics step of k * interval
    EXPECT_NEAR(r.frames[k].time, k * 0.25, 0.0015) << k;
  EXPECT_TRUE(r.frames.front().paddles[0].contact && r.frames.front().paddles[1].contact);
  EXPECT_GT(r.frames.front().paddles[0].force[2], 10.0);  // the thigh paddle pushes up
}

TEST(Replay, AStoredTrialReplaysToItselfAndAnEditedOneIsRefused) {
  const Config config = parse_config("", "<test>", {"protocol.goal=[0.28,-0.05]", "protocol.hold_time=1"});
  const TrialResult result = run_trial(scene(), config);
  testing::TempDir dir;
  TrialMeta meta;
  meta.identity.config_hash = hash_text(config_identity(config));
  testing::write_text(dir / "trial.yaml", dump_config(config));
  write_trial(dir.path(), result, meta);
  const TrialFolder folder = read_trial_folder(dir.path());
  const Replay replay = replay_trial(scene(), folder, 0.5);
  EXPECT_EQ(replay.recording.size(), static_cast<std::size_t>(frame_count(result.metrics.simulated_time, 0.5)));

  TrialFolder edited = folder;
  char& platform = edited.steps_csv[edited.steps_csv.size() - 2];  // the last row's platform flag
  platform = platform == '0' ? '1' : '0';
  EXPECT_THROW(replay_trial(scene(), edited, 0.5), TrialFolderError);
}

}  // namespace
}  // namespace limbmpc::experiment
