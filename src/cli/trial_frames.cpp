#include "cli/trial_frames.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "common/atomic_file.hpp"
#include "common/json.hpp"
#include "sim/render_frames.hpp"
#include "sim/render_video.hpp"

namespace limbmpc::cli {
namespace {

constexpr double kMetresPerNewton = 0.0025;  // 100 N is drawn 0.25 m long
constexpr std::array<float, 4> kGhost = {0.55f, 0.75f, 1.0f, 0.3f};
constexpr std::array<std::array<float, 4>, 2> kArrow = {{{1.0f, 0.55f, 0.1f, 1.0f}, {1.0f, 0.85f, 0.1f, 1.0f}}};

std::string printf_string(const char* format, auto... args) {
  char text[256];
  std::snprintf(text, sizeof text, format, args...);
  return text;
}

std::string angle(double rad) { return printf_string("%.3f rad  (%.1f deg)", rad, rad * 180.0 / M_PI); }

std::string force(const experiment::PaddleView& p) {
  if (!p.contact) return "no contact";
  return printf_string("%.1f N", std::hypot(p.force[0], p.force[2]));
}

void add_arrows(const experiment::TrialFrame& frame, sim::Overlay& overlay) {
  for (std::size_t i = 0; i < frame.paddles.size(); ++i) {
    const experiment::PaddleView& p = frame.paddles[i];
    if (!p.contact) continue;
    // The force the paddle applies to the leg, drawn pushing at the contact.
    sim::Arrow a;
    a.to = p.point;
    for (int k = 0; k < 3; ++k) a.from[k] = p.point[k] - kMetresPerNewton * p.force[k];
    a.rgba = kArrow[i % kArrow.size()];
    overlay.arrows.push_back(a);
  }
}

}  // namespace

// "upper_arm" as a caption label: "Upper arm".
static std::string label(std::string name) {
  for (char& ch : name)
    if (ch == '_') ch = ' ';
  if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

sim::Overlay frame_overlay(const experiment::TrialFrame& f, const CaptionContext& c) {
  sim::Overlay o;
  add_arrows(f, o);
  const sim::LimbDescription& limb = *c.limb;
  // Each link's angle, each later joint's relative angle, each paddle's force.
  o.labels = "Time\nPhase";
  o.values = printf_string("%.2f s of %.2f", f.time, c.simulated_time) + "\n" + experiment::to_string(f.phase);
  for (int k = 0; k < limb.link_count() && k < f.q.size(); ++k) {
    o.labels += "\n" + label(limb.links[k].name);
    o.values += "\n" + angle(f.q[k]);
  }
  for (int k = 1; k < limb.link_count() && k < f.q.size(); ++k) {
    o.labels += "\n" + label(limb.links[k].joint_name);
    o.values += "\n" + angle(f.q[k] - f.q[k - 1]);
  }
  for (std::size_t i = 0; i < f.paddles.size() && i < c.paddle_names.size(); ++i) {
    o.labels += "\n" + label(c.paddle_names[i]) + " paddle";
    o.values += "\n" + force(f.paddles[i]);
  }
  std::string goal;
  for (std::size_t k = 0; k < c.goal.size(); ++k) goal += (k ? ", " : "") + printf_string("%.3f", c.goal[k]);
  o.title = c.trial_id + "\nghost: the goal (" + goal + ") rad" +
            "\narrows: paddle forces on the " + limb.noun + ", 0.25 m per 100 N";
  if (c.speed != 1.0) o.title += printf_string("\nplayed at x%g", c.speed);
  return o;
}

sim::Overlay panel_overlay(const experiment::TrialFrame& f, const std::string& name,
                           const std::vector<std::string>& link_names) {
  sim::Overlay o;
  add_arrows(f, o);
  o.labels = name;
  o.values = printf_string("t = %.1f s  ", f.time);
  for (std::size_t k = 0; k < link_names.size() && static_cast<Eigen::Index>(k) < f.q.size(); ++k)
    o.values += printf_string("%s %s %.2f", k ? "," : "", link_names[k].c_str(), f.q[static_cast<Eigen::Index>(k)]);
  o.values += " rad";
  return o;
}

std::array<float, 3> phase_colour(experiment::Phase phase) {
  switch (phase) {
    case experiment::Phase::settle: return {0.5f, 0.5f, 0.5f};
    case experiment::Phase::lift: return {0.25f, 0.5f, 0.95f};
    case experiment::Phase::hold_goal: return {0.3f, 0.8f, 0.4f};
    case experiment::Phase::lower: return {0.95f, 0.6f, 0.2f};
    case experiment::Phase::hold_start: return {0.65f, 0.45f, 0.85f};
  }
  return {1.0f, 1.0f, 1.0f};
}

void add_look_options(CLI::App* sub, Look& look) {
  sub->add_option("--quality", look.quality,
                  "fast (no shadows), shadows (the key light's) or high (every shadow, 4x anti-aliasing)")
      ->check(CLI::IsMember({"fast", "shadows", "high"}));
  sub->add_option("--view", look.view, "body: the scene's side camera; leg: framed on the leg")
      ->check(CLI::IsMember({"body", "leg"}));
}

sim::ViewOptions view_options(const Look& look, int height) {
  sim::ViewOptions v;
  v.font_scale = height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  if (look.quality == "high") return v;  // the scene's lights, 4x multisampling
  v.samples = 0;
  v.shadow_lights = look.quality == "fast" ? 0 : 1;
  v.shadow_size = 1024;
  return v;
}

void prepare_view(sim::SceneView& view, const Look& look, const sim::Scene& scene, const experiment::Config& config,
                  const experiment::TrialRecording& recording, const std::vector<std::size_t>& shown, double aspect) {
  const std::vector<double> goal = experiment::goal_qpos(scene, config);
  view.set_ghost(goal.data(), scene.ids().limb_visual_geoms, kGhost);
  if (look.view != "leg") return;
  std::vector<const mjtNum*> states = {goal.data()};
  for (std::size_t k : shown) states.push_back(recording.qpos_at(k));
  // The leg alone: the goal pose has its paddles parked far below.
  view.frame_geoms(states, scene.ids().limb_visual_geoms, aspect);
}

void add_video_options(CLI::App* sub, VideoSettings& s) {
  sub->add_option("--fps", s.fps, "Frames per second of video (default 30)")->check(CLI::Range(1.0, 240.0));
  sub->add_option("--speed", s.speed, "Playback speed: trial seconds per video second (default 1)")
      ->check(CLI::Range(0.01, 100.0));
  sub->add_option("--width", s.width, "Pixels, even (default 1280)")->check(CLI::Range(16, 3840));
  sub->add_option("--height", s.height, "Pixels, even (default 720)")->check(CLI::Range(16, 2160));
  sub->add_option("--crf", s.crf, "x264 quality, 0-51, lower is better (default 20)")->check(CLI::Range(0, 51));
  add_look_options(sub, s.look);
  sub->add_option("--timing", s.timing, "Also write the time spent (simulation, rendering, encoding) as JSON here");
}

void check_video_output(const std::filesystem::path& out, const VideoSettings& s) {
  if (s.width % 2 != 0 || s.height % 2 != 0)
    throw std::invalid_argument("--width and --height must be even (H.264 in yuv420p halves them for colour)");
  const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) throw std::invalid_argument(out.string() + ": no folder " + dir.string());
  if (std::filesystem::is_directory(out)) throw std::invalid_argument(out.string() + " is a folder, not a file");
}

VideoTiming write_trial_video(const sim::Scene& scene, const experiment::Config& config,
                              const experiment::TrialRecording& recording, const CaptionContext& context,
                              const VideoSettings& s, const std::filesystem::path& out) {
  sim::FrameRenderer renderer(scene.model(), s.width, s.height, view_options(s.look, s.height));
  std::vector<std::size_t> shown;  // every tenth frame is enough to frame the leg
  for (std::size_t k = 0; k < recording.size(); k += 10) shown.push_back(k);
  shown.push_back(recording.size() - 1);
  prepare_view(renderer.view(), s.look, scene, config, recording, shown, double(s.width) / s.height);
  sim::EncoderOptions encoding;
  encoding.width = s.width;
  encoding.height = s.height;
  encoding.fps = s.fps;
  encoding.crf = s.crf;
  sim::VideoEncoder encoder(out, encoding);
  VideoTiming t;
  using Clock = std::chrono::steady_clock;
  for (std::size_t k = 0; k < recording.size(); ++k) {
    const auto t0 = Clock::now();
    const auto& rgb = renderer.render(recording.qpos_at(k), frame_overlay(recording.frames[k], context));
    t.render_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    encoder.write(rgb.data());
  }
  encoder.finish();
  t.frames = encoder.frames();
  t.encode_seconds = encoder.blocked_seconds();
  t.ffmpeg_cpu_seconds = encoder.ffmpeg_cpu_seconds();
  return t;
}

void report_video(const std::filesystem::path& out, const experiment::TrialRecording& r, const VideoSettings& s,
                  const VideoTiming& t, double simulation_seconds) {
  const double n = static_cast<double>(std::max(1L, t.frames));
  const double total = simulation_seconds + t.render_seconds + t.encode_seconds;
  std::fprintf(stderr,
               "wrote %s: %ld frames, %.3f s at %g fps (trial %.3f s at x%g), %dx%d H.264 yuv420p\n"
               "time %.2f s: simulation %.2f s (%.2f ms/frame), rendering %.2f s (%.2f ms/frame), "
               "waiting on ffmpeg %.2f s (%.2f ms/frame; ffmpeg used %.2f s of CPU, %.2f ms/frame)\n",
               out.c_str(), t.frames, n / s.fps, s.fps, r.simulated_time, s.speed, s.width, s.height, total,
               simulation_seconds, 1e3 * simulation_seconds / n, t.render_seconds, 1e3 * t.render_seconds / n,
               t.encode_seconds, 1e3 * t.encode_seconds / n, t.ffmpeg_cpu_seconds, 1e3 * t.ffmpeg_cpu_seconds / n);
  if (s.timing.empty()) return;
  Json j;
  j["frames"] = t.frames;
  j["fps"] = json_number(s.fps);
  j["speed"] = json_number(s.speed);
  j["width"] = s.width;
  j["height"] = s.height;
  j["simulated_time"] = json_number(r.simulated_time);
  j["simulation_seconds"] = json_number(simulation_seconds);
  j["render_seconds"] = json_number(t.render_seconds);
  j["encode_wait_seconds"] = json_number(t.encode_seconds);
  j["ffmpeg_cpu_seconds"] = json_number(t.ffmpeg_cpu_seconds);
  j["total_seconds"] = json_number(total);
  write_file_atomically(s.timing, json_text(j));
}

}  // namespace limbmpc::cli
