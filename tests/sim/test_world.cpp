// The MuJoCo world: scene contents, static hold, trunk stillness, paddle
// dynamics, platform geometry and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/paper_leg.hpp"
#include "experiment/protocol/placement.hpp"
#include "limb/equilibrium.hpp"
#include "sim/mujoco_errors.hpp"
#include "sim/world.hpp"

namespace limbmpc::sim {
namespace {

const Scene& scene() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

TEST(Scene, LoadsWithTheOriginalSegmentMasses) {
  const mjModel* m = scene().model();
  const SceneIds& ids = scene().ids();
  // 9.7 + 14.2 + 12.82 + 1.03 + 6.02 + 2 (2.35 + 1.4 + 0.5) + 2 (12.3 + 3.76 + 1.19)
  EXPECT_NEAR(m->body_subtreemass[ids.base], 86.77, 1e-9);
  EXPECT_NEAR(m->body_mass[ids.links[0]], 12.3, 1e-12);
  EXPECT_NEAR(m->body_subtreemass[ids.links[1]], 4.95, 1e-12);
  EXPECT_NEAR(m->body_mass[ids.distal], 1.19, 1e-12);
  for (const PaddleIds& p : ids.paddles) {
    EXPECT_NEAR(p.mass, 1.0, 1e-12);
    EXPECT_NEAR(2 * m->geom_size[3 * p.geom + 0], 0.15, 1e-12);
    EXPECT_NEAR(2 * m->geom_size[3 * p.geom + 1], 0.104, 1e-12);
    // Paddle-leg friction combines to 0.5 (MuJoCo takes the larger).
    for (int g : ids.limb_geoms) EXPECT_DOUBLE_EQ(std::max(m->geom_friction[3 * g], m->geom_friction[3 * p.geom]), 0.5);
  }
  EXPECT_NEAR(m->jnt_range[2 * ids.joints[0] + 1], 2.051, 1e-12);
  EXPECT_NEAR(m->jnt_range[2 * ids.joints[1]], -1.824, 1e-12);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[ids.joints[1]]], 1.0);
  // Not welded: the pelvis has a free joint.
  EXPECT_EQ(m->jnt_type[m->body_jntadr[ids.base]], mjJNT_FREE);
}

TEST(Scene, MissingFileIsAClearError) {
  try {
    Scene::load("/nonexistent/scene.xml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"), std::string::npos);
  }
}


using experiment::Placement;
using experiment::place_paddles;

bool touches_platform(World& w) {
  Measurement r;
  w.measure(r);
  return r.leg_touches_platform;
}

TEST(Scene, PlatformClearsTheStartPoseAndStopsALowShank) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  EXPECT_FALSE(touches_platform(w));
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.157, -0.44}));
  EXPECT_TRUE(touches_platform(w));
}

struct Hold {
  double worst_angle_error = 0.0;
  double worst_trunk = 0.0;
  Measurement last;
};

Hold hold(World& w, double seconds, const limb::JointVector& pose) {
  Hold h;
  const int steps = static_cast<int>(std::lround(seconds / w.model()->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    w.step(&h.last);
    h.worst_angle_error = std::max(h.worst_angle_error, (h.last.q - pose).lpNorm<Eigen::Infinity>());
    h.worst_trunk = std::max(h.worst_trunk, h.last.trunk_displacement);
  }
  return h;
}

TEST(World, StaticHoldAtTheStartPoseMatchesTheQuasistaticModel) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  const Placement placed = place_paddles(w);
  limb::JointVector start(2);
  start << 0.2, -0.1;
  hold(w, 1.0, start);  // settle
  w.reset_reference();
  const Hold h = hold(w, 10.0, start);
  EXPECT_LE(h.worst_angle_error, 0.01);
  RecordProperty("worst_angle_error_rad", std::to_string(h.worst_angle_error));

  // Against the planar model of the simulated leg that placed the paddles.
  for (int i = 0; i < 2; ++i) {
    const limb::Vec2 measured = h.last.paddles[i].force;
    const limb::Vec2 predicted = placed.predicted_force.segment<2>(2 * i);
    EXPECT_EQ(h.last.paddles[i].contacts > 0, true);
    EXPECT_LE((measured - predicted).norm(), 0.05 * predicted.norm()) << "paddle " << i;
  }
  // Against the controller's nominal model (the paper's cylinders, shank
  // centre of mass at mid-length, no foot) the gap is the model error, and
  // it is larger than 15 %: the 1.19 kg foot moves the shank's centre of mass
  // to 0.66 of its length, so the shank paddle carries about a third more and
  // the thigh paddle about a quarter less than the nominal model predicts.
  // This asserts the foot's effect (sign and size) and reports it.
  limb::LimbParams nominal = testing::paper_leg();
  nominal.gravity_form = limb::GravityForm::energy_gradient;
  const limb::ContactVector f_nominal = limb::normal_holding_force(limb::LimbModel(nominal), start);
  double gaps[2];
  for (int i = 0; i < 2; ++i) {
    const double measured = h.last.paddles[i].force.norm(), predicted = f_nominal.segment<2>(2 * i).norm();
    gaps[i] = (measured - predicted) / predicted;
    RecordProperty(i == 0 ? "thigh_force_gap_vs_nominal" : "shank_force_gap_vs_nominal", std::to_string(gaps[i]));
    std::printf("paddle %d: measured %.2f N, nominal model %.2f N, gap %+.1f %%\n", i, measured, predicted, 100 * gaps[i]);
  }
  EXPECT_LT(gaps[0], -0.1);
  EXPECT_GT(gaps[0], -0.4);
  EXPECT_GT(gaps[1], 0.1);
  EXPECT_LT(gaps[1], 0.45);
  // Total support differs far less: both legs weigh 17.25 kg.
  const double total_measured = h.last.paddles[0].force.y() + h.last.paddles[1].force.y();
  const double total_nominal = f_nominal[1] + f_nominal[3];
  EXPECT_LE(std::abs(total_measured - total_nominal), 0.15 * total_nominal);
  // The simulated leg's shank centre of mass is beyond mid-length: the foot.
  EXPECT_GT(placed.true_leg.links[1].com_fraction, 0.6);
}

TEST(World, TrunkStaysPutForAMinuteWithTheLegLifted) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.628, 0.385}));  // the paper's Goal 1
  place_paddles(w);
  limb::JointVector pose(2);
  pose << 0.628, 0.385;
  hold(w, 1.0, pose);
  w.reset_reference();
  const Hold h = hold(w, 60.0, pose);
  // The scene's target: under 0.2 mm of creep in a minute's steady hold.
  EXPECT_LT(h.worst_trunk, 0.0002);
  // At this steep pose the leg creeps down along the paddles a little (the
  // simulated contact normals are not the model's); the trial's MPC corrects
  // that, the bare hold does not.
  EXPECT_LE(h.worst_angle_error, 0.05);
  RecordProperty("trunk_displacement_m", std::to_string(h.worst_trunk));
}

TEST(World, FreePaddleFollowsTheMassSpringDamperItShouldBe) {
  // The shank paddle alone, far below the leg: m x'' = -k (x - x_eq) - d x'.
  WorldConfig config;
  const double k = 1000.0, d = 600.0;
  World w(scene(), config);
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));  // parks the paddles 1 m down, clear of everything
  w.reset_reference();
  const limb::Vec2 start = w.controller().paddle_position(w.data(), 1);
  const double step = 0.01;
  w.controller().set_equilibrium(1, start + limb::Vec2(step, step));
  w.controller().set_equilibrium(0, w.controller().paddle_position(w.data(), 0));
  // Overdamped roots of m s^2 + d s + k = 0 (m = 1).
  const double disc = std::sqrt(d * d - 4 * k), s1 = (-d + disc) / 2, s2 = (-d - disc) / 2;
  double worst = 0.0;
  for (int n = 1; n <= 3000; ++n) {
    w.step();
    const double t = w.time();
    const double expected = step * (1 - (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1));
    const limb::Vec2 now = w.controller().paddle_position(w.data(), 1) - start;
    worst = std::max({worst, std::abs(now.x() - expected), std::abs(now.y() - expected)});
  }
  // Euler at 1 ms against the continuous solution: within 1 % of the step.
  EXPECT_LE(worst, 0.01 * step);
  const limb::Vec2 end = w.controller().paddle_position(w.data(), 1) - start;
  EXPECT_NEAR(end.x(), step * (1 - std::exp(s1 * 3.0)), 1e-4 * step);
}

// A paddle without contact has no contact point: it reads NaN, not what
// the Measurement held before (it was left as it was, uninitialised in a
// fresh one).
TEST(World, APaddleWithoutContactReadsNoContactPoint) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  place_paddles(w);
  Measurement r;
  w.measure(r);
  ASSERT_GT(r.paddles[0].contacts + r.paddles[1].contacts, 0) << "placed paddles should touch the leg";
  // Pull both paddles 20 cm below the leg: the leg rests on the platform.
  for (int i = 0; i < 2; ++i)
    w.controller().set_equilibrium(i, w.controller().equilibrium(i) - limb::Vec2(0.0, 0.2));
  for (int k = 0; k < 1500; ++k) w.step();
  for (int i = 0; i < 2; ++i) r.paddles[i].contact_point = limb::Vec2(123.0, 456.0);  // a stale value
  w.measure(r);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(r.paddles[i].contacts, 0) << "paddle " << i << " still touches the leg";
    EXPECT_TRUE(std::isnan(r.paddles[i].contact_point[0]) && std::isnan(r.paddles[i].contact_point[1]))
        << "paddle " << i << ": " << r.paddles[i].contact_point.transpose();
  }
  Measurement fresh;
  w.measure(fresh);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(fresh.paddles[i].contact_point.array().isNaN().all()) << i;
}

TEST(World, SameStateSameTrajectory) {
  World a(scene(), WorldConfig{}), b(scene(), WorldConfig{});
  for (World* w : {&a, &b}) {
    w->set_limb_pose(limb::joint_vector(std::vector<double>{0.3, 0.0}));
    place_paddles(*w);
  }
  for (int k = 0; k < 3000; ++k) {
    a.step();
    b.step();
  }
  const mjModel* m = a.model();
  for (int i = 0; i < m->nq; ++i) ASSERT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << "qpos " << i;
  for (int i = 0; i < m->nv; ++i) ASSERT_EQ(a.data()->qvel[i], b.data()->qvel[i]) << "qvel " << i;
}

TEST(World, StiffnessAndDampingComeFromCode) {
  WorldConfig config;
  config.gains.resize(2);  // the limb file's two paddles
  config.gains[0].hinge_damping = 7.0;
  World w(scene(), config);
  EXPECT_DOUBLE_EQ(w.model()->dof_damping[scene().ids().paddles[0].dof_pitch], 7.0);
  // The shared scene is untouched.
  EXPECT_DOUBLE_EQ(scene().model()->dof_damping[scene().ids().paddles[0].dof_pitch], 0.0);
}

// The force reported for an instant must be the one MuJoCo computes for that
// instant: mj_forward on a copy of the state (positions, velocities, the
// applied forces of that step and the solver's warm start) gives it exactly.
TEST(World, ForceReadAtAStepEqualsMjForwardOnACopyOfThatState) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  place_paddles(w);
  // Drop the equilibria 3 cm: the leg falls onto the sinking paddles and
  // contacts come and go.
  for (int i = 0; i < 2; ++i)
    w.controller().set_equilibrium(i, w.controller().equilibrium(i) - limb::Vec2(0.0, 0.03));
  const mjModel* m = w.model();
  DataPtr copy(mj_makeData(m));
  const Sensor sensor(scene());
  Measurement reading, reference;
  double worst = 0.0, worst_at_change = 0.0;
  int changes = 0, previous_ncon = w.data()->ncon, previous_nefc = w.data()->nefc;
  for (int k = 0; k < 3000; ++k) {
    if (k == 1500)  // and then push it up 6 cm: the knee leaves its limit
      for (int i = 0; i < 2; ++i)
        w.controller().set_equilibrium(i, w.controller().equilibrium(i) + limb::Vec2(0.0, 0.06));
    const mjData* d = w.data();
    copy->time = d->time;
    mju_copy(copy->qpos, d->qpos, m->nq);
    mju_copy(copy->qvel, d->qvel, m->nv);
    mju_copy(copy->qacc_warmstart, d->qacc_warmstart, m->nv);
    w.step(&reading);
    mju_copy(copy->qfrc_applied, w.data()->qfrc_applied, m->nv);
    mj_forward(m, copy.get());
    sensor.read(m, copy.get(), reference);
    double err = 0.0;
    for (int i = 0; i < 2; ++i) err = std::max(err, (reading.paddles[i].force - reference.paddles[i].force).lpNorm<Eigen::Infinity>());
    worst = std::max(worst, err);
    // A contact or a joint limit switched on or off: the constraint rows moved.
    if (copy->ncon != previous_ncon || copy->nefc != previous_nefc) {
      ++changes;
      worst_at_change = std::max(worst_at_change, err);
    }
    previous_ncon = copy->ncon;
    previous_nefc = copy->nefc;
  }
  EXPECT_GE(changes, 1) << "the constraint set never changed: the test would prove little";
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(worst_at_change, 1e-9);
  RecordProperty("contact_set_changes", changes);
  std::printf("constraint set changed at %d steps; worst force difference %.3g N (%.3g N at a change)\n", changes, worst,
              worst_at_change);
}

// The shipped scene with its <size> element replaced, written to a temporary file.
std::string scene_with_size(const std::string& size_element, const std::string& name) {
  std::ifstream in(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string shipped = "<size njmax=\"500\" nconmax=\"200\"/>";
  const auto at = xml.find(shipped);
  if (at == std::string::npos) throw std::runtime_error("the scene's <size> element changed: update this test");
  xml.replace(at, shipped.size(), size_element);
  const std::string path = (std::filesystem::temp_directory_path() / (name + ".xml")).string();
  std::ofstream(path) << xml;
  return path;
}

TEST(World, ImpedanceLawAddsToTheAppliedForcesOfOtherSources) {
  World w(scene(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  mjData* d = w.data();
  const PaddleIds& p = scene().ids().paddles[0];
  mju_zero(d->qfrc_applied, w.model()->nv);
  w.controller().apply(w.model(), d);
  const double alone = d->qfrc_applied[p.dof_x];
  mju_zero(d->qfrc_applied, w.model()->nv);
  d->qfrc_applied[p.dof_x] = 5.0;  // another source's push
  w.controller().apply(w.model(), d);
  EXPECT_DOUBLE_EQ(d->qfrc_applied[p.dof_x], 5.0 + alone);
}

TEST(World, AMujocoErrorIsAnExceptionNotAnExit) {
  // A stack just large enough to compile the scene (at rest, few contacts)
  // and too small once the paddles press on the leg: MuJoCo's mj_stackAlloc
  // calls mju_error, whose default handler would wait for Enter and exit.
  const Scene tiny = Scene::load(scene_with_size("<size njmax=\"500\" nconmax=\"200\" nstack=\"1000\"/>", "limbmpc_tiny_stack"));
  try {
    World w(tiny, WorldConfig{});
    w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
    place_paddles(w);
    for (int k = 0; k < 100; ++k) w.step();
    FAIL() << "expected a MujocoError";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("Stack overflow"), std::string::npos) << e.what();
  }
  // The thread goes on using MuJoCo normally afterwards.
  World ok(scene(), WorldConfig{});
  ok.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  ok.step();
  EXPECT_FALSE(ok.faulted());
}

TEST(World, AFullConstraintBufferIsAFault) {
  const Scene small = Scene::load(scene_with_size("<size njmax=\"4\" nconmax=\"200\"/>", "limbmpc_small_njmax"));
  World w(small, WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  place_paddles(w);
  for (int k = 0; k < 10 && !w.faulted(); ++k) w.step();
  ASSERT_TRUE(w.faulted());
  EXPECT_NE(w.fault().find("constraint buffer full"), std::string::npos) << w.fault();
}

}  // namespace
}  // namespace limbmpc::sim
