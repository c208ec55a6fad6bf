#include "experiment/config/scene_source.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/number_format.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/config/human.hpp"
#include "sim/human_scene.hpp"
#include "sim/tissue_scene.hpp"

namespace limbmpc::experiment {

SceneSource scene_source(const Config& config) {
  SceneSource s;
  s.limb = &limb_description(config);
  if (config.human.is_paper_ragdoll()) {
    s.path = scene_path(config);
    std::ifstream in(s.path, std::ios::binary);
    if (!in) throw std::runtime_error(s.path + ": cannot read");
    std::stringstream bytes;
    bytes << in.rdbuf();
    s.text = bytes.str();
    s.label = s.path;
  } else {
    const HumanConfig& h = config.human;
    s.text = sim::human_scene_mjcf(body_segments(h), *s.limb);
    s.label = std::string("generated scene (") + (s.limb == &sim::right_leg() ? "" : s.limb->name + ", ") +
              limb::to_string(h.sex) + ", " + format_number(h.stature) + " m, " +
              format_number(h.mass) + " kg)";
  }
  // Soft tissue: a sprung face under each paddle, compiled from the text
  // (the built-in scenes include no other file).
  if (config.human.tissue != TissueState::none) {
    std::vector<std::string> links;
    for (const auto& p : config.paddles) links.push_back(p.link);
    s.text = sim::with_tissue(s.text, *s.limb,
                              tissue_springs(config.human.tissue, config.human.tissue_scale, links), s.label);
    s.label += std::string(" with ") + to_string(config.human.tissue) + " tissue";
    s.path.clear();
  }
  s.digest = hash_text(s.text);
  return s;
}

sim::Scene load_scene(const SceneSource& source) {
  return source.generated() ? sim::Scene::from_text(source.text, source.label, *source.limb)
                            : sim::Scene::load(source.path, *source.limb);
}

sim::Scene load_scene(const Config& config) { return load_scene(scene_source(config)); }

}  // namespace limbmpc::experiment
