// limbmpc scene: the exact MJCF a trial with this config would simulate
// (the scene file's bytes, or the text generated for the config's human).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "experiment/config/scene_source.hpp"

namespace limbmpc::cli {
namespace {

struct SceneOptions {
  std::string config;
  std::vector<std::string> set;
  std::string out;
};

int run_scene(const SceneOptions& opt) {
  const experiment::Config config = opt.config.empty() ? experiment::parse_config("", "<defaults>", opt.set)
                                                       : experiment::load_config(opt.config, opt.set);
  const experiment::SceneSource source = experiment::scene_source(config);
  // Compile it first: a scene MuJoCo rejects is an error, not a file.
  const sim::Scene scene = experiment::load_scene(source);
  write_file_atomically(opt.out, source.text);
  const mjModel* m = scene.model();
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  std::cerr << "wrote " << opt.out << ": " << source.label << ", " << m->nbody - 1 << " bodies, " << mass
            << " kg (paddles included), digest " << source.digest << "\n";
  return kExitOk;
}

}  // namespace

Command add_scene_command(CLI::App& app) {
  auto opt = std::make_shared<SceneOptions>();
  CLI::App* sub = app.add_subcommand("scene", "Write the MJCF scene a trial with this config simulates");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's ragdoll)")->check(CLI::ExistingFile);
  sub->add_option("--set", opt->set, "Override a config key, e.g. --set human.preset=female_p05");
  sub->add_option("--out", opt->out, "MJCF file to write")->required();
  sub->footer("Exit status: 0 written, 2 bad input (a bad config names file, line, column and key).");
  return {sub, [opt] { return run_scene(*opt); }};
}

}  // namespace limbmpc::cli
