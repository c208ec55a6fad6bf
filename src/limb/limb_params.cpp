#include "limb/limb_params.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace limbmpc::limb {
namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument(field + ": " + why);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

void validate(const LimbParams& p) {
  const int m = static_cast<int>(p.links.size());
  const int n = static_cast<int>(p.contacts.size());
  require(m >= 1 && m <= kMaxJoints, "links",
          "need 1.." + std::to_string(kMaxJoints) + " links, got " + std::to_string(m));
  require(n >= 1 && n <= kMaxContacts, "contacts",
          "need 1.." + std::to_string(kMaxContacts) + " contacts, got " + std::to_string(n));
  require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity", "must be finite and >= 0");
  for (int k = 0; k < m; ++k) {
    const LinkParams& l = p.links[k];
    const std::string f = "links[" + std::to_string(k) + "]";
    require(finite_positive(l.length), f + ".length", "must be > 0");
    require(finite_positive(l.mass), f + ".mass", "must be > 0");
    require(std::isfinite(l.radius) && l.radius >= 0.0, f + ".radius", "must be >= 0");
    require(std::isfinite(l.reach) && l.reach >= 0.0, f + ".reach", "must be >= 0");
    require(std::isfinite(l.com_fraction) && l.com_fraction >= 0.0 && l.com_fraction <= 1.0,
            f + ".com_fraction", "must lie in [0, 1]");
  }
  for (int i = 0; i < n; ++i) {
    const ContactParams& c = p.contacts[i];
    const std::string f = "contacts[" + std::to_string(i) + "]";
    require(c.link >= 0 && c.link < m, f + ".link", "names no link of the chain");
    require(std::isfinite(c.distance) && c.distance >= 0.0 &&
                c.distance <= p.links[c.link].contact_reach(),
            f + ".distance", "must lie on its link, in [0, length]");
    require(std::isnan(c.radius) || (std::isfinite(c.radius) && c.radius >= 0.0), f + ".radius",
            "must be >= 0 (or unset: the link's)");
    require(c.stiffness.allFinite(), f + ".stiffness", "must be finite");
    require(c.stiffness.isApprox(c.stiffness.transpose()), f + ".stiffness",
            "must be symmetric");
    require((c.stiffness.eigenvalues().real().array() > 0.0).all(), f + ".stiffness",
            "must be positive definite");
  }
}

const char* to_string(GravityForm form) {
  switch (form) {
    case GravityForm::paper_eq20: return "paper_eq20";
    case GravityForm::energy_gradient: return "energy_gradient";
  }
  return "unknown";
}

}  // namespace limbmpc::limb
