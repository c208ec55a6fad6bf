// limbmpc filmstrip: one PNG of a trial's key moments side by side, like
// the paper's Fig. 3 (start, lift, goal, lower, end), from its re-simulation.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/trial_frames.hpp"
#include "experiment/config/scene_source.hpp"
#include "sim/png_file.hpp"
#include "sim/render_frames.hpp"

namespace limbmpc::cli {
namespace {

constexpr double kInterval = 0.05;  // s between the recorded states a moment is picked from
constexpr int kGap = 4;             // pixels between panels

struct FilmstripOptions {
  std::string trial, out;
  int frames = 0;
  int width = 480, height = 360;
  Look look{"high", "leg"};  // five frames: the best look costs nothing
};

struct Moment {
  std::size_t frame;
  std::string name;
};

// Start, the middle of the lift, the goal reached, the middle of the
// lowering and the end; those a failed trial never got to are left out.
std::vector<Moment> key_moments(const experiment::TrialRecording& r) {
  using experiment::Phase;
  auto span = [&](Phase p) {
    const auto is = [p](const experiment::TrialFrame& f) { return f.phase == p; };
    const auto first = std::find_if(r.frames.begin(), r.frames.end(), is);
    const auto last = std::find_if(first, r.frames.end(), [&](const auto& f) { return !is(f); });
    return std::pair<std::size_t, std::size_t>(first - r.frames.begin(), last - r.frames.begin());
  };
  std::vector<Moment> m = {{0, "start"}};
  const auto [lift0, lift1] = span(Phase::lift);
  if (lift1 > lift0) m.push_back({(lift0 + lift1) / 2, "lift"});
  const auto [goal0, goal1] = span(Phase::hold_goal);
  if (goal1 > goal0) m.push_back({goal0, "goal"});
  const auto [lower0, lower1] = span(Phase::lower);
  if (lower1 > lower0) m.push_back({(lower0 + lower1) / 2, "lower"});
  m.push_back({r.size() - 1, "end"});
  m.erase(std::unique(m.begin(), m.end(), [](const Moment& a, const Moment& b) { return a.frame == b.frame; }),
          m.end());
  return m;
}

std::vector<Moment> even_moments(const experiment::TrialRecording& r, int n) {
  std::vector<Moment> m;
  for (int k = 0; k < n; ++k) {
    const std::size_t i = n == 1 ? 0 : (r.size() - 1) * static_cast<std::size_t>(k) / static_cast<std::size_t>(n - 1);
    m.push_back({i, experiment::to_string(r.frames[i].phase)});
  }
  return m;
}

int run_filmstrip(const FilmstripOptions& opt) {
  const std::filesystem::path out(opt.out);
  if (!std::filesystem::is_directory(out.has_parent_path() ? out.parent_path() : "."))
    throw std::invalid_argument(opt.out + ": no such folder");
  const experiment::TrialFolder folder = experiment::read_trial_folder(opt.trial);
  const sim::Scene scene = experiment::load_scene(folder.config);
  const experiment::Replay replay = experiment::replay_trial(scene, folder, kInterval);
  const experiment::TrialRecording& r = replay.recording;
  const std::vector<Moment> moments = opt.frames > 0 ? even_moments(r, opt.frames) : key_moments(r);

  sim::FrameRenderer renderer(scene.model(), opt.width, opt.height, view_options(opt.look, opt.height));
  std::vector<std::size_t> shown;
  for (const Moment& m : moments) shown.push_back(m.frame);
  prepare_view(renderer.view(), opt.look, scene, folder.config, r, shown, double(opt.width) / opt.height);
  const int n = static_cast<int>(moments.size());
  const int width = n * opt.width + (n - 1) * kGap;
  const std::size_t row = static_cast<std::size_t>(width) * 3, panel_row = static_cast<std::size_t>(opt.width) * 3;
  std::vector<unsigned char> strip(row * opt.height, 40);
  for (int k = 0; k < n; ++k) {
    const Moment& m = moments[k];
    const auto& rgb =
        renderer.render(r.qpos_at(m.frame), panel_overlay(r.frames[m.frame], m.name, scene.ids().limb->link_names()));
    for (int y = 0; y < opt.height; ++y)
      std::memcpy(strip.data() + y * row + static_cast<std::size_t>(k) * (opt.width + kGap) * 3,
                  rgb.data() + y * panel_row, panel_row);
  }
  sim::write_png(opt.out, width, opt.height, strip);
  std::cerr << "wrote " << opt.out << ": " << n << " frames of " << folder.id << " (";
  for (int k = 0; k < n; ++k) std::cerr << (k ? ", " : "") << moments[k].name << " " << r.frames[moments[k].frame].time << " s";
  std::cerr << ")\n";
  return kExitOk;
}

}  // namespace

Command add_filmstrip_command(CLI::App& app) {
  auto opt = std::make_shared<FilmstripOptions>();
  CLI::App* sub = app.add_subcommand("filmstrip", "One PNG of a stored trial's key moments side by side (Fig. 3)");
  sub->add_option("trial", opt->trial, "A trial folder: RUN/trials/ID, or a `limbmpc trial --out` folder")
      ->required();
  sub->add_option("--out", opt->out, "PNG file to write")->required();
  sub->add_option("--frames", opt->frames,
                  "N evenly spaced frames instead of the key moments (start, lift, goal, lower, end)")
      ->check(CLI::Range(1, 50));
  sub->add_option("--width", opt->width, "Pixels per frame (default 480)")->check(CLI::Range(16, 3840));
  sub->add_option("--height", opt->height, "Pixels per frame (default 360)")->check(CLI::Range(16, 2160));
  add_look_options(sub, opt->look);
  sub->footer("--quality defaults to high and --view to leg here.\n"
              "The trial is simulated again from its trial.yaml and must reproduce its steps.csv byte for byte.\n"
              "Exit status: 0 written, 1 rendering failed, 2 bad input; nothing is written unless the whole PNG is.");
  return {sub, [opt] { return run_filmstrip(*opt); }};
}

}  // namespace limbmpc::cli
