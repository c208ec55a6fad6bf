#include "sim/sensing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace limbmpc::sim {

double link_angle(const mjData* d, int body) {
  const mjtNum* r = d->xmat + 9 * body;  // row-major; column 0 is the body's x axis
  return std::atan2(r[6], r[0]);
}

namespace {
std::vector<int> described_links(const Scene& scene) {
  std::vector<int> out;
  for (const auto& p : scene.ids().limb->paddles) out.push_back(scene.ids().limb->link_index(p.link));
  return out;
}
}  // namespace

Sensor::Sensor(const Scene& scene) : Sensor(scene, described_links(scene)) {}

Sensor::Sensor(const Scene& scene, std::vector<int> paddle_links)
    : ids_(scene.ids()),
      paddle_links_(std::move(paddle_links)),
      reference_along_(paddle_links_.size(), 0.0),
      reference_contact_(paddle_links_.size(), 0.0) {
  if (static_cast<int>(paddle_links_.size()) != ids_.paddle_count())
    throw std::invalid_argument("the sensor needs a link for each of the scene's " +
                                std::to_string(ids_.paddle_count()) + " paddles");
  for (const int k : paddle_links_)
    if (k < 0 || k >= ids_.link_count()) throw std::invalid_argument("a paddle's link index is out of range");
}

void Sensor::read(const mjModel* m, const mjData* d, Measurement& out) const {
  const int links = ids_.link_count(), paddles = ids_.paddle_count();
  out.q.resize(links);
  for (int k = 0; k < links; ++k) out.q[k] = link_angle(d, ids_.links[k]);
  out.leg_touches_platform = false;
  out.paddles.resize(paddles);
  for (int i = 0; i < paddles; ++i) {
    PaddleReading& p = out.paddles[i];
    const int body = ids_.paddles[i].body;  // its origin is the box centre
    p.position = limb::Vec2(d->xpos[3 * body], d->xpos[3 * body + 2]);
    p.force.setZero();
    p.contacts = 0;
  }
  std::array<limb::Vec2, limb::kMaxContacts> weighted;
  std::array<double, limb::kMaxContacts> weight;
  for (int i = 0; i < paddles; ++i) {
    weighted[i].setZero();
    weight[i] = 0.0;
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool leg1 = ids_.is_limb_geom[con.geom1], leg2 = ids_.is_limb_geom[con.geom2];
    if ((leg1 && ids_.is_platform_geom[con.geom2]) || (leg2 && ids_.is_platform_geom[con.geom1]))
      out.leg_touches_platform = true;
    for (int i = 0; i < paddles; ++i) {
      const int paddle = ids_.paddles[i].geom;
      if (!((con.geom1 == paddle && leg2) || (con.geom2 == paddle && leg1))) continue;
      mjtNum local[6];
      mj_contactForce(m, d, c, local);
      // The contact-frame force acts on geom2 from geom1 along the frame's
      // rows (normal first, pointing from geom1 to geom2).
      mjtNum world[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) world[a] += local[k] * con.frame[3 * k + a];
      const double sign = con.geom2 == paddle ? -1.0 : 1.0;  // we want the force on the leg
      PaddleReading& p = out.paddles[i];
      p.force += sign * limb::Vec2(world[0], world[2]);
      ++p.contacts;
      const double w = std::max(1e-12, std::abs(local[0]));
      weighted[i] += w * limb::Vec2(con.pos[0], con.pos[2]);
      weight[i] += w;
    }
  }
  for (int i = 0; i < paddles; ++i) {
    PaddleReading& p = out.paddles[i];
    // No contact, no contact point: NaN, never what the reading held before.
    p.contact_point = p.contacts > 0 ? limb::Vec2(weighted[i] / weight[i])
                                     : limb::Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    // Positions along the link from its proximal joint (the body origin).
    const int link = paddle_links_[i], body = ids_.links[link];
    const limb::Vec2 joint(d->xpos[3 * body], d->xpos[3 * body + 2]);
    const limb::Vec2 axis(std::cos(out.q[link]), std::sin(out.q[link]));
    p.along_link = (p.position - joint).dot(axis);
    p.slip = std::abs(p.along_link - reference_along_[i]);
    if (p.contacts > 0) p.contact_along_link = (p.contact_point - joint).dot(axis);
    p.contact_shift = std::abs(p.contact_along_link - reference_contact_[i]);
  }
  const mjtNum* pelvis = d->xpos + 3 * ids_.base;
  double sq = 0.0;
  for (int k = 0; k < 3; ++k) sq += (pelvis[k] - reference_pelvis_[k]) * (pelvis[k] - reference_pelvis_[k]);
  out.trunk_displacement = std::sqrt(sq);
}

void Sensor::set_reference(const mjModel* m, const mjData* d) {
  std::fill(reference_along_.begin(), reference_along_.end(), 0.0);
  std::fill(reference_contact_.begin(), reference_contact_.end(), 0.0);
  const mjtNum* pelvis = d->xpos + 3 * ids_.base;
  for (int k = 0; k < 3; ++k) reference_pelvis_[k] = pelvis[k];
  Measurement now;
  read(m, d, now);
  for (int i = 0; i < ids_.paddle_count(); ++i) {
    reference_along_[i] = now.paddles[i].along_link;
    reference_contact_[i] = now.paddles[i].contact_along_link;
  }
}

}  // namespace limbmpc::sim
