#include "experiment/config/tissue.hpp"

#include <stdexcept>

namespace limbmpc::experiment {

const char* to_string(TissueState state) {
  switch (state) {
    case TissueState::none: return "none";
    case TissueState::relaxed: return "relaxed";
    case TissueState::tensed: return "tensed";
  }
  return "none";
}

bool parse_tissue(const std::string& text, TissueState& out) {
  for (const TissueState s : {TissueState::none, TissueState::relaxed, TissueState::tensed})
    if (text == to_string(s)) {
      out = s;
      return true;
    }
  return false;
}

double relaxed_tissue_stiffness(const std::string& link) {
  // N/m. Schiebl et al. 2025: 4.5 N/mm across the upper arm; the shank taken
  // the same, the thigh 1.5 times softer (J Biomech 2022;135:111032).
  if (link == "upper_arm" || link == "forearm" || link == "shank") return 4500.0;
  if (link == "thigh") return 3000.0;
  return -1.0;
}

std::vector<sim::TissueSpring> tissue_springs(TissueState state, double scale,
                                              const std::vector<std::string>& paddle_links) {
  std::vector<sim::TissueSpring> out;
  if (state == TissueState::none) return out;
  for (const std::string& link : paddle_links) {
    const double relaxed = relaxed_tissue_stiffness(link);
    if (relaxed < 0.0) throw std::invalid_argument("no tissue stiffness is known for the " + link);
    sim::TissueSpring s;
    s.stiffness = relaxed * (state == TissueState::tensed ? 2.0 : 1.0) * scale;
    s.damping = s.stiffness * kTissueTimeConstant;
    out.push_back(s);
  }
  return out;
}

double series_stiffness(double paddle, double tissue) { return paddle * tissue / (paddle + tissue); }

}  // namespace limbmpc::experiment
