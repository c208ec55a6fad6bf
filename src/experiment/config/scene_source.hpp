// Which MJCF a trial simulates: a file (scene.model, or the built-in paper
// ragdoll models/supine_human.xml) or the text generated for the config's
// human. Its digest names it in the config hash and the runner's cache, so
// that a changed body or scene file is a changed trial.
#pragma once

#include <string>

#include "experiment/config/config.hpp"
#include "sim/scene.hpp"

namespace limbmpc::experiment {

struct SceneSource {
  std::string path;    // the file, or "" for a generated scene
  std::string text;    // the MJCF text (the file's bytes, or the generated text)
  std::string digest;  // hash_text(text)
  std::string label;   // for messages: the path, or "generated scene (<body>)"
  const sim::LimbDescription* limb = &sim::right_leg();  // the limb the scene is read for
  bool generated() const { return path.empty(); }
};

// Throws std::runtime_error if the scene file cannot be read.
SceneSource scene_source(const Config& config);

// Compiles it: a file through its path (so that anything it includes
// resolves), generated text from memory.
sim::Scene load_scene(const SceneSource& source);
sim::Scene load_scene(const Config& config);

}  // namespace limbmpc::experiment
