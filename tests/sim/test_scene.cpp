// The scene's physics against the earlier scene's: the same human (masses,
// inertias, joints), collision only through MuJoCo's analytic pairs, the
// paddle-leg friction limit at the paper's 0.5, contacts that carry load.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "experiment/protocol/placement.hpp"
#include "sim/world.hpp"

namespace limbmpc::sim {
namespace {

const Scene& current() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/models/supine_human.xml");
  return s;
}
const Scene& earlier() {
  static const Scene s = Scene::load(LIMBMPC_SOURCE_DIR "/bench/scenes/supine_human_17715cc.xml");
  return s;
}

void expect_close(const mjtNum* a, const mjtNum* b, int n, double tol, const std::string& what) {
  for (int k = 0; k < n; ++k) EXPECT_NEAR(a[k], b[k], tol * std::max(1.0, std::abs(b[k]))) << what << "[" << k << "]";
}

TEST(Scene, InertiasEqualTheEarlierScene) {
  // The earlier scene derived its inertias from its shapes; this one states
  // them. Every body of the earlier scene exists here with the same mass,
  // centre of mass, principal axes, inertia and place in the tree.
  const mjModel* a = current().model();
  const mjModel* b = earlier().model();
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->nv, b->nv);
  for (int body = 0; body < b->nbody; ++body) {
    const char* name = mj_id2name(b, mjOBJ_BODY, body);
    const int other = name ? mj_name2id(a, mjOBJ_BODY, name) : 0;
    ASSERT_GE(other, 0) << name;
    const std::string what = name ? name : "world";
    EXPECT_NEAR(a->body_mass[other], b->body_mass[body], 1e-12) << what;
    expect_close(a->body_ipos + 3 * other, b->body_ipos + 3 * body, 3, 1e-12, what + " ipos");
    expect_close(a->body_inertia + 3 * other, b->body_inertia + 3 * body, 3, 1e-12, what + " inertia");
    // The same frame up to the quaternion's sign.
    const double dot = mju_dot(a->body_iquat + 4 * other, b->body_iquat + 4 * body, 4);
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-12) << what << " iquat";
    expect_close(a->body_pos + 3 * other, b->body_pos + 3 * body, 3, 1e-12, what + " pos");
    expect_close(a->body_quat + 4 * other, b->body_quat + 4 * body, 4, 1e-12, what + " quat");
    const int parent_a = a->body_parentid[other], parent_b = b->body_parentid[body];
    EXPECT_STREQ(mj_id2name(a, mjOBJ_BODY, parent_a) ? mj_id2name(a, mjOBJ_BODY, parent_a) : "",
                 mj_id2name(b, mjOBJ_BODY, parent_b) ? mj_id2name(b, mjOBJ_BODY, parent_b) : "")
        << what;
  }
  for (int j = 0; j < b->njnt; ++j) {
    const int other = mj_name2id(a, mjOBJ_JOINT, mj_id2name(b, mjOBJ_JOINT, j));
    ASSERT_GE(other, 0);
    EXPECT_EQ(a->jnt_type[other], b->jnt_type[j]);
    expect_close(a->jnt_range + 2 * other, b->jnt_range + 2 * j, 2, 0.0, "range");
    EXPECT_EQ(a->dof_damping[a->jnt_dofadr[other]], b->dof_damping[b->jnt_dofadr[j]]);
  }
}

bool can_collide(const mjModel* m, int g1, int g2) {
  if (m->body_weldid[m->geom_bodyid[g1]] == m->body_weldid[m->geom_bodyid[g2]]) return false;
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) || (m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

TEST(Scene, AnalyticCollisionPairsSaveTheLegsOwnShapeAndNoVisualGeomCollides) {
  const mjModel* m = current().model();
  auto key = [](int t1, int t2) { return std::min(t1, t2) * 100 + std::max(t1, t2); };
  // MuJoCo 2.2's analytic colliders (the rest go through its general convex one).
  const std::set<int> analytic = {
      key(mjGEOM_PLANE, mjGEOM_SPHERE),    key(mjGEOM_PLANE, mjGEOM_CAPSULE), key(mjGEOM_PLANE, mjGEOM_BOX),
      key(mjGEOM_PLANE, mjGEOM_CYLINDER),  key(mjGEOM_SPHERE, mjGEOM_SPHERE), key(mjGEOM_SPHERE, mjGEOM_CAPSULE),
      key(mjGEOM_SPHERE, mjGEOM_BOX),      key(mjGEOM_CAPSULE, mjGEOM_CAPSULE), key(mjGEOM_CAPSULE, mjGEOM_BOX),
      key(mjGEOM_BOX, mjGEOM_BOX)};
  // The one exception: the right leg collides through its own ellipsoids
  // (MuJoCo's convex collider against the paddle boxes, its plane routine
  // against the platform), so that a paddle rocks on it as before.
  const SceneIds& ids = current().ids();
  auto leg_ellipsoid = [&](int g) { return ids.is_limb_geom[g] && m->geom_type[g] == mjGEOM_ELLIPSOID; };
  int pairs = 0;
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    const bool collides = m->geom_contype[g1] || m->geom_conaffinity[g1];
    // Visual shapes are in groups 0-2 and never collide; collision shapes are hidden in 3.
    if (m->geom_group[g1] < 3 && m->geom_type[g1] != mjGEOM_BOX && !current().ids().is_limb_geom[g1]) {
      EXPECT_FALSE(collides) << mj_id2name(m, mjOBJ_GEOM, g1) << " is visual but collides";
    }
    for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
      if (!can_collide(m, g1, g2)) continue;
      ++pairs;
      if (leg_ellipsoid(g1) || leg_ellipsoid(g2)) continue;
      EXPECT_TRUE(analytic.count(key(m->geom_type[g1], m->geom_type[g2])))
          << mj_id2name(m, mjOBJ_GEOM, g1) << " and " << mj_id2name(m, mjOBJ_GEOM, g2);
    }
  }
  // The platform with 5 supports and 3 leg geoms, each paddle with the thigh and shin.
  EXPECT_EQ(pairs, 8 + 4);
}

TEST(Scene, AtRestOnlyTheSupportsAndThePaddlesTouch) {
  World w(current(), WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(w);
  for (int k = 0; k < 2000; ++k) w.step();
  const mjModel* m = w.model();
  const mjData* d = w.data();
  int supports = 0, paddles = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const std::string g1 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom1), g2 = mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom2);
    supports += g1.rfind("support_", 0) == 0 || g2.rfind("support_", 0) == 0;
    paddles += g1.rfind("paddle_", 0) == 0 || g2.rfind("paddle_", 0) == 0;
  }
  EXPECT_EQ(supports, 5);  // both shoulders and elbows, the left heel
  EXPECT_EQ(paddles, 2);   // one point each, on the leg's ellipsoids
  EXPECT_EQ(d->ncon, supports + paddles);
}

// |tangential| / normal force of a paddle's contacts with the leg, in the
// contacts' own frames (on the ellipsoid the normal tilts as the paddle rocks).
double friction_ratio(const World& w, int paddle) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  const SceneIds& ids = w.scene().ids();
  double normal = 0.0, tangential = 0.0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int g = ids.paddles[paddle].geom;
    if (!((con.geom1 == g && ids.is_limb_geom[con.geom2]) || (con.geom2 == g && ids.is_limb_geom[con.geom1]))) continue;
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    normal += f[0];
    tangential += std::hypot(f[1], f[2]);
  }
  return normal > 1.0 ? tangential / normal : 0.0;
}

// Pulls a paddle along its link at 1 cm/s until it slides on the leg; the
// largest tangential-to-normal force ratio before it does.
double sliding_ratio(const Scene& scene, int paddle, double direction) {
  World w(scene, WorldConfig{});
  w.set_limb_pose(limb::joint_vector(std::vector<double>{0.2, -0.1}));
  experiment::place_paddles(w);
  for (int k = 0; k < 1000; ++k) w.step();
  w.reset_reference();
  Measurement m;
  w.step(&m);
  double largest = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double a = m.q[paddle];
    const limb::Vec2 axis(std::cos(a), std::sin(a));
    w.controller().set_equilibrium(paddle, w.controller().equilibrium(paddle) + direction * 1e-5 * axis);
    w.step(&m);
    largest = std::max(largest, friction_ratio(w, paddle));
    if (m.paddles[paddle].slip > 0.002) return largest;  // 2 mm along the leg: it slides
  }
  return -1.0;
}

TEST(Scene, APaddleSticksUntilTheCoulombLimitOfTheLegsFriction) {
  // The paper sets 0.5 between end effector and leg.
  for (int paddle = 0; paddle < 2; ++paddle)
    for (double direction : {1.0, -1.0}) {
      const double ratio = sliding_ratio(current(), paddle, direction);
      EXPECT_NEAR(ratio, 0.5, 0.01) << "paddle " << paddle << ", direction " << direction;
      RecordProperty("sliding_ratio_paddle" + std::to_string(paddle) + (direction > 0 ? "_distal" : "_proximal"),
                     std::to_string(ratio));
    }
  // The earlier scene's pyramidal cones (with noslip) slid at half of it:
  // MuJoCo's regularised solution shares the normal force between both
  // tangent directions' pyramid edges, so one direction gets mu / 2.
  const double earlier_ratio = sliding_ratio(earlier(), 1, 1.0);
  EXPECT_NEAR(earlier_ratio, 0.25, 0.01);
  RecordProperty("sliding_ratio_17715cc_scene", std::to_string(earlier_ratio));
}

}  // namespace
}  // namespace limbmpc::sim
