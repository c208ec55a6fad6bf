// The arm's scenes (models/supine_human_arm.xml and the generated one): the
// leg scene's body with the right arm articulated, the ranges and damping the
// file cites, the arm resting on the paddles and the trunk on five supports,
// and the controller's model of the arm equal to the arm MuJoCo simulates.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "experiment/config/config.hpp"
#include "experiment/protocol/hold.hpp"
#include "experiment/config/human.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "limb/anthropometry.hpp"
#include "sim/human_scene.hpp"
#include "sim/world.hpp"

namespace limbmpc::sim {
namespace {

const Scene& ragdoll_arm() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human_arm.xml", right_arm());
  return s;
}
const Scene& ragdoll_leg() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}
Scene generated_arm(limb::Sex sex, double stature, double mass) {
  return Scene::from_text(human_scene_mjcf(limb::de_leva_body(sex, stature, mass), right_arm()), "generated arm",
                          right_arm());
}
Scene generated_leg(limb::Sex sex, double stature, double mass) {
  return Scene::from_text(human_scene_mjcf(limb::de_leva_body(sex, stature, mass)), "generated leg");
}

int id(const mjModel* m, mjtObj type, const char* name) {
  const int k = mj_name2id(m, type, name);
  EXPECT_GE(k, 0) << name;
  return k;
}

double human_mass(const mjModel* m) {
  double total = 0.0;
  for (int k = 1; k < m->nbody; ++k)
    if (std::string(mj_id2name(m, mjOBJ_BODY, k)).rfind("paddle_", 0) != 0) total += m->body_mass[k];
  return total;
}

// The arm's hinges as the scene file cites them (AAOS normal ranges, the
// ragdoll's damping), the leg's gone.
void expect_arm_joints(const mjModel* m) {
  const int shoulder = id(m, mjOBJ_JOINT, "r_shoulder"), elbow = id(m, mjOBJ_JOINT, "r_elbow");
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * shoulder], -1.047);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * shoulder + 1], 3.142);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * elbow], 0.0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * elbow + 1], 2.618);
  for (const int j : {shoulder, elbow}) {
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], 1.0);
    EXPECT_DOUBLE_EQ(m->jnt_axis[3 * j + 1], -1.0);  // about -y: a positive angle lifts
  }
  for (const char* leg : {"r_hip", "r_knee", "r_ankle"}) EXPECT_LT(mj_name2id(m, mjOBJ_JOINT, leg), 0) << leg;
  EXPECT_EQ(m->njnt, 1 + 2 + 2 * 3);  // root, shoulder, elbow, two paddles' three joints
}

TEST(ArmScene, TheRagdollsArmIsArticulatedWithTheSameBody) {
  const mjModel* arm = ragdoll_arm().model();
  const mjModel* leg = ragdoll_leg().model();
  EXPECT_NEAR(human_mass(arm), 86.77, 1e-9);
  EXPECT_NEAR(human_mass(arm), human_mass(leg), 1e-9);
  expect_arm_joints(arm);
  EXPECT_DOUBLE_EQ(arm->body_mass[id(arm, mjOBJ_BODY, "r_upper_arm")], 2.35);
  EXPECT_NEAR(arm->body_subtreemass[id(arm, mjOBJ_BODY, "r_forearm")], 1.4 + 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(arm->body_pos[3 * id(arm, mjOBJ_BODY, "r_forearm")], 0.29);
  EXPECT_DOUBLE_EQ(arm->body_pos[3 * id(arm, mjOBJ_BODY, "r_hand")], 0.26);
  const SceneIds& ids = ragdoll_arm().ids();
  EXPECT_EQ(ids.limb, &right_arm());
  EXPECT_EQ(ids.distal_joint, -1);  // the hand is welded
  // The paddles' face: 0.10 m x 0.07 m (the file says why), 1 kg.
  for (const PaddleIds& p : ids.paddles) {
    EXPECT_DOUBLE_EQ(arm->geom_size[3 * p.geom], 0.05);
    EXPECT_DOUBLE_EQ(arm->geom_size[3 * p.geom + 1], 0.035);
    EXPECT_DOUBLE_EQ(p.mass, 1.0);
  }
  // Only the arm's links and hand collide as the limb; the hand never meets a paddle.
  EXPECT_EQ(ids.limb_geoms.size(), 3u);
  EXPECT_EQ(arm->geom_conaffinity[id(arm, mjOBJ_GEOM, "r_hand")], 0);
}

TEST(ArmScene, TheGeneratedArmIsDeLevasAndHasTheFilesStructure) {
  for (const auto& [sex, stature, mass] : {std::tuple{limb::Sex::female, 1.52, 50.0}, std::tuple{limb::Sex::male, 1.87, 95.0},
                                          std::tuple{limb::Sex::female, 1.62, 58.0}}) {
    const limb::BodySegments b = limb::de_leva_body(sex, stature, mass);
    const Scene scene = generated_arm(sex, stature, mass);
    const mjModel* m = scene.model();
    const std::string who = std::to_string(stature) + " m " + std::to_string(mass) + " kg";
    EXPECT_NEAR(human_mass(m), human_mass(generated_leg(sex, stature, mass).model()), 1e-9) << who;
    expect_arm_joints(m);
    EXPECT_NEAR(m->body_mass[id(m, mjOBJ_BODY, "r_upper_arm")], b.upper_arm.mass, 1e-12) << who;
    EXPECT_NEAR(m->body_subtreemass[id(m, mjOBJ_BODY, "r_forearm")], b.forearm.mass + b.hand.mass, 1e-12) << who;
    EXPECT_NEAR(m->body_pos[3 * id(m, mjOBJ_BODY, "r_forearm")], b.upper_arm.length, 1e-12) << who;
    EXPECT_NEAR(m->body_pos[3 * id(m, mjOBJ_BODY, "r_hand")], b.forearm.length, 1e-12) << who;
    EXPECT_NEAR(m->body_ipos[3 * id(m, mjOBJ_BODY, "r_upper_arm")] / b.upper_arm.length, b.upper_arm.com_fraction, 1e-9);
    // Every body, joint and geom of the file, with the same parent, type and collision bits.
    const mjModel* f = ragdoll_arm().model();
    ASSERT_EQ(m->nbody, f->nbody) << who;
    ASSERT_EQ(m->ngeom, f->ngeom) << who;
    for (int k = 1; k < f->nbody; ++k) {
      const int other = id(m, mjOBJ_BODY, mj_id2name(f, mjOBJ_BODY, k));
      EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, m->body_parentid[other]), mj_id2name(f, mjOBJ_BODY, f->body_parentid[k]));
    }
    for (int g = 0; g < f->ngeom; ++g) {
      const char* name = mj_id2name(f, mjOBJ_GEOM, g);
      const int other = id(m, mjOBJ_GEOM, name);
      EXPECT_EQ(m->geom_type[other], f->geom_type[g]) << name;
      EXPECT_EQ(m->geom_contype[other], f->geom_contype[g]) << name;
      EXPECT_EQ(m->geom_conaffinity[other], f->geom_conaffinity[g]) << name;
      EXPECT_EQ(m->geom_bodyid[other] == 0, f->geom_bodyid[g] == 0) << name;
    }
  }
}

// Lifted to the start pose with the paddles placed: the trunk on its five
// supports (touching at their lowest points), the arm on the two paddles
// only, for the ragdoll and generated bodies.
TEST(ArmScene, TheTrunkRestsOnFiveSupportsAndTheArmOnThePaddlesAlone) {
  std::vector<Scene> scenes;
  scenes.push_back(Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human_arm.xml", right_arm()));
  scenes.push_back(generated_arm(limb::Sex::female, 1.45, 40.0));
  scenes.push_back(generated_arm(limb::Sex::male, 2.0, 140.0));
  for (const Scene& scene : scenes) {
    World w(scene, WorldConfig{});
    w.set_limb_pose(limb::joint_vector(std::vector<double>{0.15, 0.35}));
    const mjModel* m = w.model();
    const mjData* d = w.data();
    int supports = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (std::string(mj_id2name(m, mjOBJ_GEOM, g)).rfind("support_", 0) != 0) continue;
      ++supports;
      EXPECT_NEAR(d->geom_xpos[3 * g + 2] - m->geom_size[3 * g], 0.0, 2e-3) << mj_id2name(m, mjOBJ_GEOM, g);
    }
    EXPECT_EQ(supports, 5) << scene.path();
    experiment::place_paddles(w);
    for (int k = 0; k < 3000; ++k) w.step();
    int support_contacts = 0, paddle_contacts = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const std::string g1 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom1), g2 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom2);
      support_contacts += g1.rfind("support_", 0) == 0 || g2.rfind("support_", 0) == 0;
      paddle_contacts += g1.rfind("paddle_", 0) == 0 || g2.rfind("paddle_", 0) == 0;
    }
    EXPECT_EQ(support_contacts, 5) << scene.path();
    EXPECT_EQ(paddle_contacts, 2) << scene.path();
    EXPECT_EQ(d->ncon, support_contacts + paddle_contacts) << scene.path();
    // Without the MPC the arm settles 0.010-0.022 rad from the placed pose
    // (measured; the leg 0.001): near the platform its links are almost in
    // line, where dq/dx_eq is about 20 rad/m (`limbmpc model --set
    // limb=right_arm --q 0.15,0.35`), so a millimetre the placement misses by
    // is a hundredth of a radian. The trial settles it before it starts.
    Measurement now;
    w.measure(now);
    EXPECT_NEAR(now.q[0], 0.15, 0.025) << scene.path();
    EXPECT_NEAR(now.q[1], 0.35, 0.025) << scene.path();
    EXPECT_FALSE(w.faulted()) << w.fault();
  }
}

// The controller's nominal arm (experiment::nominal_links) is the arm MuJoCo
// simulates, read off the scene: lengths, masses and centres of mass exactly,
// contact radii within 1 mm (the paddles sit near, not at, the ellipsoids'
// middles on a generated arm).
TEST(ArmModel, TheControllersArmIsTheSimulatedArm) {
  for (const char* human : {"{}", "{preset: female_p05}", "{preset: male_p95}", "{sex: male, stature: 1.7, mass: 120}"}) {
    const experiment::Config config = experiment::parse_config(std::string("limb: right_arm\nhuman: ") + human + "\n", "arm.yaml");
    const Scene scene = experiment::load_scene(config);
    World w(scene, experiment::world_config(config));
    w.set_limb_pose(limb::joint_vector(std::vector<double>{0.4, 0.8}));
    const limb::LimbParams world = experiment::simulated_leg(w);
    const std::vector<limb::LinkParams> nominal = experiment::nominal_links(config.human, sim::right_arm());
    ASSERT_EQ(world.links.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(world.links[k].name, nominal[k].name);
      EXPECT_NEAR(world.links[k].length, nominal[k].length, 1e-12) << human << k;
      EXPECT_NEAR(world.links[k].mass, nominal[k].mass, 1e-12) << human << k;
      EXPECT_NEAR(world.links[k].com_fraction, nominal[k].com_fraction, 1e-9) << human << k;
      EXPECT_NEAR(world.links[k].radius, nominal[k].radius, 1e-3) << human << k;
    }
  }
}

// The paddles hold the arm at a lifted pose for 10 s with no MPC: the
// quasistatic placement is the arm's static balance in MuJoCo.
TEST(ArmHold, ThePaddlesHoldTheArmWhereThePlacementPutsIt) {
  const experiment::Config config = experiment::parse_config("limb: right_arm\n", "arm.yaml");
  const Scene scene = experiment::load_scene(config);
  experiment::HoldOptions o;
  o.q = {0.6, 1.0};
  o.seconds = 10.0;
  const experiment::HoldResult r = experiment::hold_pose(scene, config, o);
  EXPECT_TRUE(r.fault.empty()) << r.fault;
  EXPECT_LT(r.worst_angle_error, 0.01);
  EXPECT_LT(r.max_trunk_displacement, 1e-3);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(r.leg_contacts[i], 1) << i;
    EXPECT_LT((r.measured_force[i] - r.predicted_force[i]).norm(), 0.05 * r.predicted_force[i].norm() + 0.5) << i;
  }
}

}  // namespace
}  // namespace limbmpc::sim
