// limbmpc render: a side view of the scene (paper Fig. 1 / Fig. 3) as PNG.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "experiment/config/scene_source.hpp"
#include "experiment/protocol/placement.hpp"
#include "experiment/protocol/world_setup.hpp"
#include "sim/render.hpp"

namespace limbmpc::cli {
namespace {

struct RenderCommandOptions {
  std::string config;
  std::vector<std::string> set;
  std::vector<double> q;  // empty: the config's protocol.start
  double time = 1.0;
  std::string out;
  int width = 1280, height = 720;
};

int run_render(const RenderCommandOptions& opt) {
  const experiment::Config config = opt.config.empty() ? experiment::parse_config("", "<defaults>", opt.set)
                                                       : experiment::load_config(opt.config, opt.set);
  const std::vector<double> q = opt.q.empty() ? config.protocol.start : opt.q;
  const sim::LimbDescription& limb = experiment::limb_description(config);
  if (static_cast<int>(q.size()) != limb.link_count())
    throw std::invalid_argument("--q needs " + std::to_string(limb.link_count()) + " angles, one per link (" +
                                limb.link_list() + ")");
  const sim::Scene scene = experiment::load_scene(config);
  sim::World world(scene, experiment::world_config(config));
  world.set_limb_pose(limb::joint_vector(q));
  experiment::place_paddles(world);
  // Let the leg settle on the paddles so that contact forces are drawn.
  const int steps = static_cast<int>(opt.time / world.model()->opt.timestep + 0.5);
  for (int k = 0; k < steps; ++k) world.step();
  sim::RenderOptions render;
  render.width = opt.width;
  render.height = opt.height;
  render.translucent_geoms = scene.ids().limb_visual_geoms;
  sim::render_png(world.model(), world.data(), opt.out, render);
  std::cerr << "wrote " << opt.out << " (q =";
  for (std::size_t k = 0; k < q.size(); ++k) std::cerr << (k ? ", " : " ") << q[k];
  std::cerr << "; t = " << world.time() << " s)\n";
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render a side view of the leg held by the paddles to PNG");
  sub->add_option("--config", opt->config, "YAML config (defaults: the paper's setup)")->check(CLI::ExistingFile);
  sub->add_option("--set", opt->set, "Override a config key, e.g. --set human.preset=female_p05");
  sub->add_option("--q", opt->q, "Link angles from horizontal, rad: thigh,shank or, with limb: right_arm, upper_arm,forearm (default: protocol.start, the paper's 0.2,-0.1)")->delimiter(',');
  sub->add_option("--time", opt->time, "Seconds to simulate the hold before the picture (default 1)")
      ->check(CLI::Range(0.0, 600.0));
  sub->add_option("--out", opt->out, "PNG file to write")->required();
  sub->add_option("--width", opt->width, "Pixels (at most 1280)")->check(CLI::Range(16, 1280));
  sub->add_option("--height", opt->height, "Pixels (at most 720)")->check(CLI::Range(16, 720));
  return {sub, [opt] { return run_render(*opt); }};
}

}  // namespace limbmpc::cli
