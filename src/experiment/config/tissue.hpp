// The person's soft tissue under each paddle (human.tissue, human.tissue_scale;
// issue 22): a normal stiffness and damping per paddle from the link it
// presses, and the series stiffness the controller's model uses when
// model.tissue says it knows the tissue. The figures and their sources are
// in docs/tissue-and-sensing.md and configs/README.md:
//  - upper arm and forearm: 4.5 N/mm, the median interface stiffness across
//    the upper arm under an exoskeleton cuff (Schiebl et al., Sensors 2025,
//    25(15):4605), relaxed;
//  - shank: the same 4.5 N/mm; thigh 1.5 times softer, 3.0 N/mm (shank about
//    1.5 x thigh: J Biomech 2022;135:111032);
//  - tensed: twice relaxed (ibid.);
//  - damping: stiffness x 0.05 s, the shortest viscoelastic time constant of
//    lower-limb tissue under indentation (Zheng & Mak, J Biomech Eng
//    1999;121:330), the one that acts over a control period.
#pragma once

#include <string>
#include <vector>

#include "sim/tissue_scene.hpp"

namespace limbmpc::experiment {

enum class TissueState { none, relaxed, tensed };
const char* to_string(TissueState state);
bool parse_tissue(const std::string& text, TissueState& out);

inline constexpr double kTissueTimeConstant = 0.05;  // s: damping = stiffness x this

// The relaxed normal stiffness over a link (N/m), by the link's name; a
// negative value for a link without a figure (a foot).
double relaxed_tissue_stiffness(const std::string& link);

// One spring per paddle, pressing the link `paddle_links[i]` names: the
// link's figure, times 2 when tensed, times `scale`.
std::vector<sim::TissueSpring> tissue_springs(TissueState state, double scale,
                                              const std::vector<std::string>& paddle_links);

// A paddle of stiffness k_p on tissue of stiffness k_t: k_p k_t / (k_p + k_t).
double series_stiffness(double paddle, double tissue);

}  // namespace limbmpc::experiment
