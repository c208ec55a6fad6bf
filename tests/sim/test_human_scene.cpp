// The generated scene: de Leva's masses, lengths, centres of mass and
// inertias in the compiled model over a grid of bodies; the structure of the
// paper ragdoll's scene; the body resting on its five supports; the passive
// joint moments MuJoCo applies against the controller's h(q).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "experiment/protocol/placement.hpp"
#include "limb/anthropometry.hpp"
#include "limb/limb_model.hpp"
#include "limb/planar_leg_passive.hpp"
#include "limb/riener_edrich_passive.hpp"
#include "sim/human_scene.hpp"
#include "sim/world.hpp"

namespace limbmpc::sim {
namespace {

const Scene& ragdoll() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}

Scene generated(limb::Sex sex, double stature, double mass) {
  return Scene::from_text(human_scene_mjcf(limb::de_leva_body(sex, stature, mass)), "generated");
}

int body(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  EXPECT_GE(id, 0) << name;
  return id;
}
double x_of(const mjModel* m, const char* name) { return m->body_pos[3 * body(m, name)]; }

struct Expect {
  const char* body;
  const limb::Segment* segment;
};

TEST(HumanScene, MassesLengthsCentresAndInertiasAreDeLevasOverAGridOfBodies) {
  for (const limb::Sex sex : {limb::Sex::male, limb::Sex::female})
    for (const double stature : {1.45, 1.6, 1.75, 1.9, 2.0})
      for (const double mass : {40.0, 70.0, 100.0, 140.0}) {
        const limb::BodySegments b = limb::de_leva_body(sex, stature, mass);
        const Scene scene = generated(sex, stature, mass);
        const mjModel* m = scene.model();
        const std::string who = std::string(limb::to_string(sex)) + " " + std::to_string(stature) + " m " +
                                std::to_string(mass) + " kg: ";
        double human = 0.0;
        for (int k = 1; k < m->nbody; ++k)
          if (std::string(mj_id2name(m, mjOBJ_BODY, k)).rfind("paddle_", 0) != 0) human += m->body_mass[k];
        EXPECT_NEAR(human / mass, 1.0, 0.01) << who << "total";
        const Expect segments[] = {
            {"pelvis", &b.lower_trunk}, {"middle_body", &b.middle_trunk}, {"upper_body", &b.upper_trunk},
            {"head", &b.head},          {"r_upper_arm", &b.upper_arm},    {"l_forearm", &b.forearm},
            {"r_hand", &b.hand},        {"r_thigh", &b.thigh},            {"l_shin", &b.shank},
            {"r_foot", &b.foot}};
        for (const Expect& e : segments) {
          const int id = body(m, e.body);
          EXPECT_NEAR(m->body_mass[id] / mass, e.segment->mass / mass, 0.01 * e.segment->mass / mass) << who << e.body;
          // Principal inertias are the radii of gyration's (in some order of axes).
          const double* inertia = m->body_inertia + 3 * id;
          EXPECT_NEAR(inertia[0] + inertia[1] + inertia[2],
                      e.segment->inertia_sagittal() + e.segment->inertia_transverse() + e.segment->inertia_longitudinal(),
                      1e-9)
              << who << e.body;
        }
        // Joint to joint along the leg and the arm.
        EXPECT_NEAR(x_of(m, "r_shin") / b.thigh.length, 1.0, 0.01) << who;
        EXPECT_NEAR(x_of(m, "r_foot") / b.shank.length, 1.0, 0.01) << who;
        EXPECT_NEAR((x_of(m, "r_forearm") - x_of(m, "r_upper_arm")) / b.upper_arm.length, 1.0, 0.01) << who;
        EXPECT_NEAR((x_of(m, "r_hand") - x_of(m, "r_forearm")) / b.forearm.length, 1.0, 0.01) << who;
        // The trunk's parts chain from mid-hip (the pelvis origin) to the vertex.
        EXPECT_NEAR(-x_of(m, "middle_body"), b.lower_trunk.length + 0.5 * b.middle_trunk.length, 1e-9) << who;
        EXPECT_NEAR(x_of(m, "middle_body") - x_of(m, "upper_body"),
                    0.5 * (b.middle_trunk.length + b.upper_trunk.length), 1e-9) << who;
        // Centres of mass along the thigh and shank, from the proximal joint.
        EXPECT_NEAR(m->body_ipos[3 * body(m, "r_thigh")] / b.thigh.length, b.thigh.com_fraction, 1e-9) << who;
        EXPECT_NEAR(m->body_ipos[3 * body(m, "r_shin")] / b.shank.length, b.shank.com_fraction, 1e-9) << who;
      }
}

TEST(HumanScene, HasTheRagdollScenesStructure) {
  const Scene scene = generated(limb::Sex::female, 1.62, 58.0);
  const mjModel* a = scene.model();
  const mjModel* b = ragdoll().model();
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->njnt, b->njnt);
  ASSERT_EQ(a->ngeom, b->ngeom);
  for (int k = 0; k < b->nbody; ++k) {
    const int other = k == 0 ? 0 : mj_name2id(a, mjOBJ_BODY, mj_id2name(b, mjOBJ_BODY, k));
    ASSERT_GE(other, 0) << mj_id2name(b, mjOBJ_BODY, k);
    EXPECT_EQ(a->body_parentid[other] == 0 ? std::string() : mj_id2name(a, mjOBJ_BODY, a->body_parentid[other]),
              b->body_parentid[k] == 0 ? std::string() : mj_id2name(b, mjOBJ_BODY, b->body_parentid[k]));
  }
  for (int j = 0; j < b->njnt; ++j) {
    const int other = mj_name2id(a, mjOBJ_JOINT, mj_id2name(b, mjOBJ_JOINT, j));
    ASSERT_GE(other, 0) << mj_id2name(b, mjOBJ_JOINT, j);
    EXPECT_EQ(a->jnt_type[other], b->jnt_type[j]);
    EXPECT_EQ(a->jnt_range[2 * other], b->jnt_range[2 * j]);
    EXPECT_EQ(a->jnt_range[2 * other + 1], b->jnt_range[2 * j + 1]);
    EXPECT_EQ(a->dof_damping[a->jnt_dofadr[other]], b->dof_damping[b->jnt_dofadr[j]]);
  }
  for (int g = 0; g < b->ngeom; ++g) {
    const char* name = mj_id2name(b, mjOBJ_GEOM, g);
    const int other = mj_name2id(a, mjOBJ_GEOM, name);
    ASSERT_GE(other, 0) << name;
    EXPECT_EQ(a->geom_type[other], b->geom_type[g]) << name;
    EXPECT_EQ(a->geom_contype[other], b->geom_contype[g]) << name;
    EXPECT_EQ(a->geom_conaffinity[other], b->geom_conaffinity[g]) << name;
    EXPECT_EQ(a->geom_group[other], b->geom_group[g]) << name;
    EXPECT_EQ(a->geom_condim[other], b->geom_condim[g]) << name;
    EXPECT_EQ(a->geom_friction[3 * other], b->geom_friction[3 * g]) << name;
  }
  EXPECT_EQ(a->opt.cone, b->opt.cone);
  EXPECT_EQ(a->opt.impratio, b->opt.impratio);
  EXPECT_EQ(a->opt.noslip_iterations, b->opt.noslip_iterations);
  EXPECT_EQ(a->nconmax, b->nconmax);
  EXPECT_EQ(a->njmax, b->njmax);
  // The same text for the same body.
  const limb::BodySegments body = limb::de_leva_body(limb::Sex::female, 1.62, 58.0);
  EXPECT_EQ(human_scene_mjcf(body), human_scene_mjcf(body));
}

TEST(HumanScene, TheBodyRestsOnItsFiveSupportsAndThePaddlesAlone) {
  for (const auto& [sex, stature, mass] : {std::tuple{limb::Sex::female, 1.45, 40.0}, std::tuple{limb::Sex::male, 2.0, 140.0},
                                          std::tuple{limb::Sex::male, 1.64, 64.8}}) {
    const Scene scene = generated(sex, stature, mass);
    World w(scene, WorldConfig{});
    w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
    const mjModel* m = w.model();
    const mjData* d = w.data();
    // Every support touches the platform (z = 0) at its lowest point.
    int supports = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (std::string(mj_id2name(m, mjOBJ_GEOM, g)).rfind("support_", 0) != 0) continue;
      ++supports;
      EXPECT_NEAR(d->geom_xpos[3 * g + 2] - m->geom_size[3 * g], 0.0, 1e-9) << mj_id2name(m, mjOBJ_GEOM, g);
    }
    EXPECT_EQ(supports, 5);
    experiment::place_paddles(w);
    for (int k = 0; k < 2000; ++k) w.step();
    int support_contacts = 0, paddle_contacts = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const std::string g1 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom1), g2 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom2);
      support_contacts += g1.rfind("support_", 0) == 0 || g2.rfind("support_", 0) == 0;
      paddle_contacts += g1.rfind("paddle_", 0) == 0 || g2.rfind("paddle_", 0) == 0;
    }
    EXPECT_EQ(support_contacts, 5) << stature;
    EXPECT_EQ(paddle_contacts, 2) << stature;
    EXPECT_EQ(d->ncon, support_contacts + paddle_contacts) << stature;
    EXPECT_FALSE(w.faulted()) << w.fault();
  }
}

TEST(PassiveJoints, MujocoAppliesTheModelsTorquesWhichAreMinusTheControllersH) {
  const Scene scene = generated(limb::Sex::male, 1.755, 74.2);
  WorldConfig config;
  config.passive = std::make_shared<limb::RienerEdrichPassive>(1.5);
  World w(scene, config);
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.628, 0.385}));
  experiment::place_paddles(w);
  const SceneIds& ids = scene.ids();
  const mjModel* m = w.model();
  for (int k = 0; k < 500; ++k) {
    const limb::LegJoints before(w.data()->qpos[ids.joint_qpos[0]], w.data()->qpos[ids.joint_qpos[1]], w.data()->qpos[ids.distal_qpos]);
    w.step();
    if (k % 100 != 99) continue;
    const mjtNum* applied = w.data()->qfrc_applied;
    const limb::LegTorques tau = config.passive->torque(before);
    const int dofs[3] = {m->jnt_dofadr[ids.joints[0]], m->jnt_dofadr[ids.joints[1]], m->jnt_dofadr[ids.distal_joint]};
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(applied[dofs[j]], tau[j]) << j;
    // The controller's h at the same pose (the shank angle is thigh + knee).
    limb::JointVector q(2);
    q << before[0], before[0] + before[1];
    for (const auto form : {limb::GravityForm::paper_eq20, limb::GravityForm::energy_gradient}) {
      const limb::PlanarLegPassive h(config.passive, before[2], form);
      const limb::JointVector hq = h.moment(q);
      const double hip = applied[dofs[0]], knee = applied[dofs[1]];
      if (form == limb::GravityForm::paper_eq20) {
        EXPECT_NEAR(hq[0], -hip, 1e-12);
        EXPECT_NEAR(hq[1], -knee, 1e-12);
      } else {
        EXPECT_NEAR(hq[0], -(hip - knee), 1e-12);
        EXPECT_NEAR(hq[1], -knee, 1e-12);
      }
    }
  }
  EXPECT_FALSE(w.faulted()) << w.fault();
}

TEST(PassiveJoints, NoneAppliesNothing) {
  World w(ragdoll(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(w);
  for (int k = 0; k < 10; ++k) w.step();
  const SceneIds& ids = ragdoll().ids();
  for (const int j : {ids.joints[0], ids.joints[1], ids.distal_joint}) EXPECT_EQ(w.data()->qfrc_applied[w.model()->jnt_dofadr[j]], 0.0);
}

}  // namespace
}  // namespace limbmpc::sim
