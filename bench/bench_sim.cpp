// Simulation benchmark: the cost of a 1 kHz step on two scenes side by side
// in one run, the earlier scene (bench/scenes/supine_human_17715cc.xml,
// frozen) and the current one (models/supine_human.xml), with MuJoCo's own
// per-stage timers, and what limbmpc adds to each step (the impedance law,
// sensing).
//
// For each scene and pose the leg is put on the placed paddles (as a trial
// starts) and held; then, in blocks that alternate between the scenes so
// that a busy machine slows both alike:
//   - closed loop: World::step (mj_step1, the impedance law, mj_step2);
//   - bare: mj_step on the same model from the same held state, with the
//     last impedance forces left in qfrc_applied;
//   - stages: MuJoCo's timers (mjcb_time) over the closed loop: collision,
//     making and projecting constraints, the constraint solve;
//   - noslip: the constraint stage's cost with and without noslip on the
//     same states (a copy of each state solved both ways; MuJoCo 2.2 has no
//     timer of its own for noslip).
//
//   - monitor: what the trial's 1 kHz metrics add to a step (issue 22): a
//     reading every step (sim::Sensor) and experiment::StepMonitor::update,
//     as blocks of World::step(&reading) + update against blocks of bare
//     World::step on the same world, alternating; and update alone.
//
//   build/bench/bench_sim [--seconds S] [--baseline FILE] [--scene FILE] [--md FILE]
// --md writes the monitor's table (with machine, load and commit) to FILE.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <memory>
#include <string>
#include <vector>

#include "common/version.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/step_monitor.hpp"
#include "experiment/config/tissue.hpp"
#include "sim/tissue_scene.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

using namespace limbmpc;
using Clock = std::chrono::steady_clock;

namespace {

mjtNum now_us() { return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count(); }

struct Pose {
  const char* name;
  double thigh, shank;
};

struct Case {
  std::string label;
  const sim::Scene* scene;
  Pose pose;
  std::unique_ptr<sim::World> world;
  mjData* bare = nullptr;  // a copy of the held state, stepped by mj_step alone
  std::vector<double> closed_us, bare_us;  // per-block means, us per step
  double timer[mjNTIMER] = {};
  long timed_steps = 0;
  double noslip_us = 0.0, constraint_us = 0.0;
  int noslip_samples = 0;
  int ncon = 0, nefc = 0;
  double sensing_us = 0.0;
  std::vector<double> plain_us, monitored_us;  // per-block means of the monitor comparison
  double update_us = 0.0;                      // StepMonitor::update alone
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void setup(Case& c) {
  c.world = std::make_unique<sim::World>(*c.scene, sim::WorldConfig{});
  c.world->set_limb_pose(limb::joint_vector(std::vector<double>{c.pose.thigh, c.pose.shank}));
  experiment::place_paddles(*c.world);
  for (int k = 0; k < 1000; ++k) c.world->step();
  c.bare = mj_makeData(c.world->model());
  mj_copyData(c.bare, c.world->model(), c.world->data());
}

void run_block(Case& c, int steps) {
  mjData* d = c.world->data();
  const mjModel* m = c.world->model();
  for (int k = 0; k < mjNTIMER; ++k) d->timer[k].duration = 0, d->timer[k].number = 0;
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) c.world->step();
  const double closed = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps;
  for (int k = 0; k < mjNTIMER; ++k) c.timer[k] += d->timer[k].duration;
  c.timed_steps += steps;
  const auto b0 = Clock::now();
  for (int k = 0; k < steps; ++k) mj_step(m, c.bare);
  const double bare = std::chrono::duration<double, std::micro>(Clock::now() - b0).count() / steps;
  c.closed_us.push_back(closed);
  c.bare_us.push_back(bare);
  c.ncon = d->ncon;
  c.nefc = d->nefc;
}

// The constraint stage on copies of the current state, with and without noslip.
void time_noslip(Case& c, int repeats) {
  const mjModel* m = c.world->model();
  mjModel* without = mj_copyModel(nullptr, m);
  without->opt.noslip_iterations = 0;
  mjData* a = mj_makeData(m);
  mjData* b = mj_makeData(without);
  double with_us = 0.0, without_us = 0.0;
  for (int r = 0; r < repeats; ++r) {
    mj_copyData(a, m, c.world->data());
    mj_copyData(b, without, c.world->data());
    mj_forward(m, a);
    mj_forward(without, b);
    with_us += a->timer[mjTIMER_CONSTRAINT].duration;
    without_us += b->timer[mjTIMER_CONSTRAINT].duration;
    a->timer[mjTIMER_CONSTRAINT].duration = b->timer[mjTIMER_CONSTRAINT].duration = 0;
    c.world->step();
  }
  c.constraint_us += with_us / repeats;
  c.noslip_us += (with_us - without_us) / repeats;
  ++c.noslip_samples;
  mj_deleteData(a);
  mj_deleteData(b);
  mj_deleteModel(without);
}

void time_sensing(Case& c, int repeats) {
  const sim::Sensor sensor(*c.scene);
  sim::Measurement reading;
  sensor.read(c.world->model(), c.world->data(), reading);
  const auto t0 = Clock::now();
  for (int r = 0; r < repeats; ++r) sensor.read(c.world->model(), c.world->data(), reading);
  c.sensing_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / repeats;
}

// Blocks of plain steps against blocks of steps read and monitored, alternating.
void time_monitor(Case& c, int blocks, int steps) {
  sim::World& w = *c.world;
  const int paddles = w.scene().ids().paddle_count();
  experiment::StepMonitor monitor(paddles, 1.0);
  sim::Measurement reading;
  w.step(&reading);
  for (int b = 0; b < blocks; ++b) {
    auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) w.step();
    c.plain_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps);
    t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
      w.step(&reading);
      monitor.update(reading, w.time());
    }
    c.monitored_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps);
  }
  const int repeats = 200000;
  const auto t0 = Clock::now();
  for (int r = 0; r < repeats; ++r) monitor.update(reading, r * 1e-3);
  c.update_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / repeats;
  if (monitor.max_force() < 0.0) std::abort();  // keeps the loop
}

std::string first_line(const char* path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  std::string baseline = LIMBMPC_SOURCE_DIR "/bench/scenes/supine_human_17715cc.xml";
  std::string current = sim::default_scene_path();
  std::string md;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (a == "--baseline") baseline = argv[i + 1];
    else if (a == "--scene") current = argv[i + 1];
    else if (a == "--md") md = argv[i + 1];
  }
  mjcb_time = now_us;
  const sim::Scene old_scene = sim::Scene::load(baseline), new_scene = sim::Scene::load(current);
  // The current scene with relaxed tissue under both paddles (human.tissue: relaxed).
  std::string text;
  {
    std::ifstream in(current);
    std::stringstream bytes;
    bytes << in.rdbuf();
    text = bytes.str();
  }
  const sim::Scene tissue_scene = sim::Scene::from_text(
      sim::with_tissue(text, sim::right_leg(),
                       experiment::tissue_springs(experiment::TissueState::relaxed, 1.0, {"thigh", "shank"}), current),
      "current with relaxed tissue");
  const Pose poses[] = {{"start", 0.2, -0.1}, {"goal1", 0.628, 0.385}};
  std::vector<Case> cases;
  for (const Pose& p : poses)
    for (const auto& [label, scene] : {std::pair{"17715cc", &old_scene}, std::pair{"current", &new_scene},
                                       std::pair{"tissue", &tissue_scene}}) {
      Case c;
      c.label = label;
      c.scene = scene;
      c.pose = p;
      cases.push_back(std::move(c));
    }
  for (Case& c : cases) setup(c);
  const int blocks = 10, per_block = std::max(100, static_cast<int>(seconds * 1000 / blocks));
  for (int b = 0; b < blocks; ++b)
    for (Case& c : cases) run_block(c, per_block);
  for (Case& c : cases) {
    time_noslip(c, 500);
    time_sensing(c, 20000);
  }
  for (int b = 0; b < blocks; ++b)
    for (Case& c : cases) time_monitor(c, 1, per_block);

  std::printf("scenes: 17715cc = %s\n        current = %s\n", baseline.c_str(), current.c_str());
  std::printf("%d blocks of %d steps per scene and pose, alternating; medians of the block means (us per step)\n\n",
              blocks, per_block);
  std::printf("%-7s %-8s %5s %5s %9s %9s %8s %8s %10s %8s %8s %11s %8s %8s\n", "pose", "scene", "ncon", "nefc",
              "bare_us", "closed_us", "kinemat", "inertia", "collision", "make", "project", "constraint", "noslip",
              "sensing");
  for (const Case& c : cases) {
    const double n = static_cast<double>(c.timed_steps);
    std::printf("%-7s %-8s %5d %5d %9.2f %9.2f %8.2f %8.2f %10.2f %8.2f %8.2f %11.2f %8.2f %8.3f\n", c.pose.name,
                c.label.c_str(), c.ncon, c.nefc, median(c.bare_us), median(c.closed_us),
                c.timer[mjTIMER_POS_KINEMATICS] / n, c.timer[mjTIMER_POS_INERTIA] / n, c.timer[mjTIMER_POS_COLLISION] / n,
                c.timer[mjTIMER_POS_MAKE] / n, c.timer[mjTIMER_POS_PROJECT] / n, c.timer[mjTIMER_CONSTRAINT] / n,
                c.noslip_us / std::max(1, c.noslip_samples), c.sensing_us);
  }
  std::printf("\n");
  for (std::size_t i = 0; i + 2 < cases.size(); i += 3) {
    const Case &old_case = cases[i], &new_case = cases[i + 1], &soft = cases[i + 2];
    std::printf("%s pose: tissue costs %.2f us per step (closed loop %.2f -> %.2f us, %+.1f %%)\n", soft.pose.name,
                median(soft.closed_us) - median(new_case.closed_us), median(new_case.closed_us),
                median(soft.closed_us), 100.0 * (median(soft.closed_us) / median(new_case.closed_us) - 1.0));
    std::printf("%s pose: bare step %.2fx faster (%.2f -> %.2f us), closed loop %.2fx\n", old_case.pose.name,
                median(old_case.bare_us) / median(new_case.bare_us), median(old_case.bare_us),
                median(new_case.bare_us), median(old_case.closed_us) / median(new_case.closed_us));
  }
  std::printf("(kinematics, inertia, collision, make, project, constraint: MuJoCo's timers per step over the closed\n"
              " loop; noslip: the constraint stage's extra cost with noslip on the same states; sensing: one reading)\n");
  // The 1 kHz metrics' cost: a reading and a monitor update every step.
  std::ostringstream t;
  // Two estimates: the parts timed alone (a reading, 20000 repeats; an update,
  // 200000) against the closed-loop step; and the difference of whole
  // monitored and plain blocks, which on a loaded machine is mostly noise.
  t << "| pose | scene | closed-loop step (us) | reading (us) | update (us) | parts, % of the step | "
       "plain block (us) | monitored block (us) | block difference (%) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Case& c : cases) {
    const double step = median(c.closed_us), plain = median(c.plain_us), with = median(c.monitored_us);
    char row[320];
    std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.3f | %.4f | %.2f | %.2f | %.2f | %+.2f |\n", c.pose.name,
                  c.label.c_str(), step, c.sensing_us, c.update_us, 100.0 * (c.sensing_us + c.update_us) / step,
                  plain, with, 100.0 * (with - plain) / plain);
    t << row;
  }
  std::printf("\n1 kHz metrics (medians of %d alternating blocks of %d steps):\n%s", blocks, per_block,
              t.str().c_str());
  if (!md.empty()) {
    std::ofstream f(md);
    f << "# The cost of the 1 kHz metrics\n\n"
      << "Written by `build/bench/bench_sim --md " << md << "` (bench/bench_sim.cpp). Every physics step of a "
      << "trial is now read (sim::Sensor) and given to experiment::StepMonitor (peak force per paddle, slip, "
      << "lost contact, platform contact, trunk displacement); before, only the control instants were read. "
      << "Blocks of " << per_block << " plain `World::step()` calls alternate with blocks of `World::step(&reading)` "
      << "+ `StepMonitor::update` on the same held world, " << blocks << " of each; the table gives medians of the "
      << "block means, and the reading and the update timed alone (the monitor's cost is their sum; the block "
      << "difference is the same cost measured whole, and under a shared machine's load mostly noise). The issue's "
      << "target: at most 2 % of the trial's physics.\n\n"
      << "- commit " << kGitCommit << (kGitDirty ? " (dirty)" : "") << ", MuJoCo " << mj_versionString() << "\n"
      << "- machine: " << std::thread::hardware_concurrency() << " hardware threads, "
      << cpu_model() << "\n"
      << "- load average at the end: " << first_line("/proc/loadavg") << " (the machine is shared)\n\n"
      << t.str();
    f << "\nTissue (human.tissue: relaxed, a sprung face under each paddle): the closed-loop step of the current "
         "scene with and without it, medians of the same alternating blocks.\n\n"
      << "| pose | without (us) | with tissue (us) | cost (us) | cost (%) |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i + 2 < cases.size(); i += 3) {
      const double without = median(cases[i + 1].closed_us), with = median(cases[i + 2].closed_us);
      char row[160];
      std::snprintf(row, sizeof row, "| %s | %.2f | %.2f | %.2f | %+.1f |\n", cases[i].pose.name, without, with,
                    with - without, 100.0 * (with / without - 1.0));
      f << row;
    }
  }
  for (Case& c : cases) mj_deleteData(c.bare);
  return 0;
}
