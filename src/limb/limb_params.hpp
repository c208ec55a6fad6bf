// Parameters of the quasistatic planar limb (paper Sec. III-A, IV-A).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "limb/limb_types.hpp"
#include "limb/passive_moment.hpp"

namespace limbmpc::limb {

// One rigid link, modelled as a cylinder (a rectangle in the plane).
struct LinkParams {
  std::string name;
  double length = 0.0;        // m, proximal joint to distal joint
  double mass = 0.0;          // kg
  double com_fraction = 0.5;  // centre of mass as a fraction of length from the proximal joint
  double radius = 0.0;        // m, contact surface lies this far below the link axis
  // m along the link that a contact may lie (0: its length). The last link
  // may carry a rigid distal body past its joint-to-joint length (a welded
  // foot whose heel a paddle supports).
  double reach = 0.0;
  double contact_reach() const { return reach > length ? reach : length; }
};

// A point contact on the underside of a link, with the stiffness of the
// Cartesian impedance that presses on it (Eq. 3).
struct ContactParams {
  int link = 0;               // index into LimbParams::links
  double distance = 0.0;      // m along the link from its proximal joint
  Mat2 stiffness = Mat2::Identity() * 1000.0;  // K_i, N/m
  // m below the link axis where the contact surface is; NaN: the link's
  // radius. A paddle under the heel presses far below the shank's axis.
  double radius = std::numeric_limits<double>::quiet_NaN();
};

// How g(q) is formed.
//  paper_eq20:      Eq. 20 as printed and as the authors' code used it: row i is
//                   the gravity moment about joint i of all links distal to it
//                   (a joint torque), paired with Jacobians in absolute angles.
//  energy_gradient: dU/dq in the same absolute angles as the Jacobians, so that
//                   g = J^T f is the true static balance of the chain.
// Both forms agree on the last row; the first rows differ by the moments of
// the distal links' weights. See docs/limb-model.md.
enum class GravityForm { paper_eq20, energy_gradient };

struct LimbParams {
  std::vector<LinkParams> links;
  std::vector<ContactParams> contacts;
  double gravity = 9.81;  // m/s^2
  GravityForm gravity_form = GravityForm::paper_eq20;
  // h(q): passive joint moments (Eq. 5). Null means h = 0, the paper's ragdoll.
  std::shared_ptr<const PassiveMoment> passive;

  // The contact surface's depth below its link's axis at contact i.
  double contact_radius(int i) const {
    const ContactParams& c = contacts[i];
    return c.radius == c.radius ? c.radius : links[c.link].radius;
  }
};

// Throws std::invalid_argument naming the offending field when a value is
// non-physical (non-positive mass or length, contact off its link, ...).
void validate(const LimbParams& params);

const char* to_string(GravityForm form);

}  // namespace limbmpc::limb
