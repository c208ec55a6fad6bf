#include "experiment/protocol/replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/number_format.hpp"
#include "common/version.hpp"
#include "common/yaml_reader.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/protocol/trial_output.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "sim/world.hpp"

namespace limbmpc::experiment {
namespace fs = std::filesystem;

int frame_count(double duration, double interval) {
  return std::max(1, static_cast<int>(std::lround(duration / interval)));
}

FrameRecorder::FrameRecorder(const sim::Scene& scene, double interval, double expected_duration)
    : scene_(scene), sensor_(scene) {
  if (!(interval > 0.0)) throw std::invalid_argument("frame interval must be positive");
  out_.interval = interval;
  out_.nq = scene.model()->nq;
  const std::size_t expected = static_cast<std::size_t>(std::max(0.0, expected_duration) / interval) + 2;
  out_.frames.reserve(expected);
  out_.qpos.reserve(expected * static_cast<std::size_t>(out_.nq));
}

void FrameRecorder::on_step(const sim::World& world, Phase phase, double trial_start) {
  if (trial_start < 0.0) return;  // still settling: not part of the trial
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const double dt = m->opt.timestep;
  const double t = std::round((world.time() - trial_start) / dt) * dt;
  while (t + 0.5 * dt >= static_cast<double>(next_) * out_.interval) {
    ++next_;
    // After mj_step2 the contacts and forces are those of the step's start.
    sensor_.read(m, d, reading_);
    TrialFrame f;
    f.time = t;
    f.phase = phase;
    f.q = reading_.q;
    f.paddles.resize(reading_.paddles.size());
    for (std::size_t i = 0; i < reading_.paddles.size(); ++i) {
      const sim::PaddleReading& p = reading_.paddles[i];
      const double y = d->xpos[3 * scene_.ids().paddles[i].body + 1];
      f.paddles[i].point = {p.contact_point[0], y, p.contact_point[1]};
      f.paddles[i].force = {p.force[0], 0.0, p.force[1]};
      f.paddles[i].contact = p.contacts > 0;
    }
    out_.frames.push_back(f);
    out_.qpos.insert(out_.qpos.end(), d->qpos, d->qpos + out_.nq);
  }
}

TrialRecording FrameRecorder::finish(double simulated_time) {
  if (out_.frames.empty()) throw TrialFolderError("the trial never began (it failed while settling): nothing to show");
  const std::size_t n = static_cast<std::size_t>(frame_count(simulated_time, out_.interval));
  const std::size_t nq = static_cast<std::size_t>(out_.nq);
  out_.frames.resize(std::min(n, out_.frames.size()));
  out_.qpos.resize(out_.frames.size() * nq);
  // The trial ended before the last frame time (by under half a frame):
  // hold its final state.
  while (out_.frames.size() < n) {
    out_.frames.push_back(out_.frames.back());
    out_.qpos.insert(out_.qpos.end(), out_.qpos.end() - static_cast<std::ptrdiff_t>(nq), out_.qpos.end());
  }
  out_.simulated_time = simulated_time;
  return std::move(out_);
}

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw TrialFolderError(p.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string stored_commit(const Json& summary) {
  const auto it = summary.find("git_commit");
  return it != summary.end() && it->is_string() ? it->get<std::string>().substr(0, 7) : "an unknown commit";
}

std::string line_of(const std::string& text, std::size_t at, int& number) {
  number = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::size_t begin = text.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t from = begin == std::string::npos || at == 0 ? 0 : begin + 1;
  return text.substr(from, text.find('\n', from) - from);
}

}  // namespace

TrialFolder read_trial_folder(const fs::path& dir) {
  TrialFolder f;
  f.dir = dir;
  f.id = fs::path(dir).lexically_normal().filename().string();
  if (f.id.empty()) f.id = fs::path(dir).lexically_normal().parent_path().filename().string();
  if (!fs::is_directory(dir)) throw TrialFolderError(dir.string() + ": not a folder");
  for (const char* name : {"summary.json", "trial.yaml", "steps.csv"})
    if (!fs::is_regular_file(dir / name))
      throw TrialFolderError(dir.string() + " is not a finished trial: it has no " + name +
                             " (a trial folder holds trial.yaml, steps.csv and summary.json)");
  try {
    f.summary = read_json_file(dir / "summary.json");
  } catch (const std::exception& e) {
    throw TrialFolderError(std::string("summary.json: ") + e.what());
  }
  if (!f.summary.is_object() || !f.summary.contains("config_hash") || !f.summary["config_hash"].is_string())
    throw TrialFolderError((dir / "summary.json").string() + ": no config_hash: not a limbmpc trial summary");
  if (f.summary.value("crashed", false))
    throw TrialFolderError(dir.string() + ": the trial crashed (" + f.summary.value("error", std::string("?")) +
                           "): there is nothing to show");
  if (f.summary.contains("id") && f.summary["id"].is_string() && !f.summary["id"].get<std::string>().empty())
    f.id = f.summary["id"].get<std::string>();
  const std::string commit = stored_commit(f.summary);
  try {
    f.config = load_config((dir / "trial.yaml").string(), {}, /*check_movement=*/false);  // as it was run
  } catch (const yaml::ConfigError& e) {
    throw TrialFolderError(std::string(e.what()) + " (is trial.yaml from another version of limbmpc? The trial was run at " +
                           commit + ")");
  }
  const std::string hash = hash_text(config_identity(f.config));
  const std::string stored = f.summary["config_hash"].get<std::string>();
  if (hash != stored)
    throw TrialFolderError((dir / "trial.yaml").string() + " does not match summary.json: config hash " + hash +
                           ", stored " + stored + ". The file was edited, written by another version of limbmpc " +
                           "(the trial was run at " + commit + ", this is " + std::string(kGitCommit).substr(0, 7) +
                           "), or the scene file has changed since");
  f.steps_csv = read_bytes(dir / "steps.csv");
  return f;
}

Replay replay_trial(const sim::Scene& scene, const TrialFolder& folder, double interval) {
  Replay r;
  const double expected = json_to_double(folder.summary.value("simulated_time", Json()), "simulated_time");
  FrameRecorder recorder(scene, interval, std::isfinite(expected) ? expected : 0.0);
  TrialHooks hooks;
  hooks.observer = &recorder;
  const auto t0 = std::chrono::steady_clock::now();
  r.result = run_trial(scene, folder.config, hooks);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string again = steps_csv_text(r.result);
  const std::string& stored = folder.steps_csv;
  const std::string why = " The trial was run at " + stored_commit(folder.summary) + ", this is " +
                          std::string(kGitCommit).substr(0, 7) +
                          ": a different build or machine, or an edited steps.csv. Rerun the trial to view it.";
  if (again != stored) {
    const auto [a, b] = std::mismatch(again.begin(), again.end(), stored.begin(), stored.end());
    int line = 0;
    const std::string mine = line_of(again, static_cast<std::size_t>(a - again.begin()), line);
    const std::string theirs = line_of(stored, static_cast<std::size_t>(b - stored.begin()), line);
    auto first_field = [](const std::string& s) { return s.substr(0, s.find(',')); };
    throw TrialFolderError((folder.dir / "steps.csv").string() + " does not match its re-simulation from line " +
                           std::to_string(line) + " (time " + first_field(theirs) + " stored, " +
                           first_field(mine) + " re-simulated)." + why);
  }
  const double stored_time = json_to_double(folder.summary.value("simulated_time", Json()), "simulated_time");
  if (format_number(stored_time) != format_number(r.result.metrics.simulated_time) ||
      folder.summary.value("failure", std::string()) != r.result.metrics.failure)
    throw TrialFolderError((folder.dir / "summary.json").string() + " does not match the re-simulation (simulated " +
                           format_number(r.result.metrics.simulated_time) + " s, stored " +
                           format_number(stored_time) + " s)." + why);
  r.recording = recorder.finish(r.result.metrics.simulated_time);
  return r;
}

std::vector<double> goal_qpos(const sim::Scene& scene, const Config& config) {
  sim::World world(scene, world_config(config));
  world.set_limb_pose(limb::joint_vector(config.protocol.goal));
  const mjModel* m = world.model();
  return {world.data()->qpos, world.data()->qpos + m->nq};
}

}  // namespace limbmpc::experiment
