#include "experiment/config_dump.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/number_format.hpp"
#include "common/schema.hpp"
#include "experiment/scene_source.hpp"

namespace limbmpc::experiment {
namespace {

std::string n(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  return format_number(v);
}

// A YAML double-quoted string: backslash escapes for quotes, backslashes
// and control characters, so that any name reads back as itself.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}
// "[a, b, ...]", as pair() writes two.
std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) out += ", ";
    out += n(v[k]);
  }
  return out + "]";
}

std::string pair(double a, double b) {
  std::string out = "[";  // appends: GCC 12 warns falsely (-Wrestrict) on "[" + std::string
  out += n(a);
  out += ", ";
  out += n(b);
  out += ']';
  return out;
}

}  // namespace

namespace {

std::string dump(const Config& c, bool derived) {
  std::ostringstream s;
  // Only a limb other than the paper's is written: a leg config's text (and
  // so its hash and trial ids) is what it was before limbs had a name.
  if (c.limb != sim::right_leg().name) s << "limb: " << c.limb << "\n";
  s << "scene:\n"
    << "  model: " << quote(c.scene.model) << "\n"
    << "  timestep: " << n(c.scene.timestep) << "\n"
    << "  paddle_hinge_damping: " << n(c.scene.paddle_hinge_damping) << "\n"
    << "  noslip_iterations: " << c.scene.noslip_iterations << "\n";
  const mpc::MpcParams& m = c.controller.mpc;
  s << "controller:\n"
    << "  type: " << quote(c.controller.type) << "\n"
    << "  rate_hz: " << n(c.controller.rate_hz) << "\n"
    << "  weights: {alpha: " << n(m.weights.alpha) << ", beta: " << n(m.weights.beta) << ", gamma: " << n(m.weights.gamma) << "}\n"
    << "  limits:\n";
  const sim::LimbDescription& limb = limb_description(c);
  for (int k = 0; k < limb.link_count(); ++k)
    s << "    " << limb.links[k].joint_name << ": " << pair(m.limits.joint[k].first, m.limits.joint[k].second) << "\n";
  s << "    step: " << n(m.limits.step) << "\n"
    << "    mu: " << n(m.limits.mu) << "\n"
    << "    f_break: " << n(m.limits.f_break) << "\n"
    << "    f_discomfort: " << n(m.limits.f_discomfort) << "\n"
    << "  solver: " << qp::to_string(m.backend) << "\n"
    << "  soft_mode: " << (m.soft_mode ? "true" : "false") << "\n"
    << "  geometric_stiffness: " << (m.geometric_stiffness ? "true" : "false") << "\n";
  // A fixed line: velocity_mpc's gain was this shared key (3 per step)
  // before controllers had options of their own, and every resolved config
  // carried it; kept so that their text, hashes and trial ids stay as they
  // were. It holds no option (config.cpp reads only this value).
  s << "  velocity_gain: 3\n";
  // The settling controller, and the options of the controllers in use (no
  // other controller's), are written where they differ from their defaults,
  // so that the configs (and hashes) from before they existed stay as they
  // were. An option's default is part of its controller, as its code is.
  if (c.controller.settle != ControllerConfig{}.settle) s << "  settle: " << quote(c.controller.settle) << "\n";
  std::vector<std::string> used = {c.controller.type};
  if (c.controller.settle != c.controller.type) used.push_back(c.controller.settle);
  for (const std::string& name : used) {
    const mpc::ControllerOptions values = c.controller.options_of(name);
    const mpc::ControllerOptions defaults = mpc::resolve_options(name, {});
    std::string lines;
    for (const schema::Key& key : mpc::controller_options(name)) {
      if (values.at(key.name) == defaults.at(key.name)) continue;
      const std::string text = schema::yaml_text(values.at(key.name));
      lines += "    " + key.name + ": " + (key.type == schema::Type::text ? quote(text) : text) + "\n";
    }
    if (!lines.empty()) s << "  " << name << ":\n" << lines;
  }
  s << "  infeasible_streak: " << c.controller.infeasible_streak << "\n";
  const SensingConfig& sn = c.sensing;
  auto list = [](const auto& v) {
    std::string out = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i > 0) out += ", ";
      out += n(v[i]);
    }
    return out + "]";
  };
  s << "sensing:\n"
    << "  angle_noise: " << n(sn.angle_noise) << "\n"
    << "  force_noise: " << n(sn.force_noise) << "\n"
    << "  angle_bias: " << list(sn.angle_bias) << "\n"
    << "  force_bias: " << list(sn.force_bias) << "\n"
    << "  latency: " << n(sn.latency) << "\n"
    << "  force_filter_hz: " << n(sn.force_filter_hz) << "\n"
    << "  seed: " << sn.seed << "\n";
  // The angle filter's keys only when it is on: the configs (and hashes)
  // from before it existed stay as they were.
  if (sn.angle_filter != sim::AngleFilterKind::none)
    s << "  angle_filter: " << sim::to_string(sn.angle_filter) << "\n"
      << "  angle_filter_hz: " << n(sn.angle_filter_hz) << "\n"
      << "  kalman_process_noise: " << n(sn.kalman_process_noise) << "\n";
  const ProtocolConfig& p = c.protocol;
  s << "protocol:\n"
    << "  start: " << numbers(p.start) << "\n"
    << "  goal: " << numbers(p.goal) << "\n"
    << "  q_step: " << n(p.trajectory.q_step) << "\n"
    << "  q_thresh: " << n(p.trajectory.q_thresh) << "\n"
    << "  q_thresh_goal: " << n(p.trajectory.q_thresh_goal) << "\n"
    << "  hold_time: " << n(p.hold_time) << "\n"
    << "  settle_time: " << n(p.settle_time) << "\n"
    << "  speed: " << n(p.speed) << "\n"
    << "  cap_factor: " << n(p.cap_factor) << "\n"
    << "  path: " << p.path << "\n"
    << "  clearance_margin: " << n(p.clearance_margin) << "\n"
    << "  skip_unreachable: " << (p.skip_unreachable ? "true" : "false") << "\n";
  s << "metrics:\n"
    << "  max_slip: " << n(c.metrics.max_slip) << "\n"
    << "  lost_contact_time: " << n(c.metrics.lost_contact_time) << "\n";
  // Written only when on: the configs (and hashes) from before it existed stay as they were.
  if (c.output.trace_hz != OutputConfig{}.trace_hz) s << "output:\n  trace_hz: " << n(c.output.trace_hz) << "\n";
  const HumanConfig& h = c.human;
  s << "human:\n";
  if (!h.preset.empty()) s << "  preset: " << h.preset << "\n";
  // A named preset's size follows from its name: a resolved sweep base that
  // spelled it out would turn an option's other preset into a custom body.
  if (!h.is_paper_ragdoll() && (derived || h.preset.empty()))
    s << "  sex: " << limb::to_string(h.sex) << "\n"
      << "  stature: " << n(h.stature) << "\n"
      << "  mass: " << n(h.mass) << "\n";
  s << "  passive_moments: " << limb::to_string(h.passive_moments) << "\n"
    << "  passive_scale: " << n(h.passive_scale) << "\n";
  // Only with tissue: the configs (and hashes) from before it existed stay as they were.
  if (h.tissue != TissueState::none)
    s << "  tissue: " << to_string(h.tissue) << "\n  tissue_scale: " << n(h.tissue_scale) << "\n";
  s << "leg:\n  gravity: " << n(c.leg.gravity) << "\n";
  const bool links = derived || c.leg.links_given;
  s << (links ? std::string("  links:\n")
                : "  # links: the person's nominal " + limb_description(c).noun + " (human)\n");
  for (const auto& l : links ? c.leg.links : std::vector<limb::LinkParams>{})
    s << "    - {name: " << quote(l.name) << ", length: " << n(l.length) << ", mass: " << n(l.mass)
      << ", radius: " << n(l.radius) << ", com_fraction: " << n(l.com_fraction)
      << (l.reach > 0.0 ? ", reach: " + n(l.reach) : std::string()) << "}\n";
  s << "paddles:\n";
  for (const auto& pd : c.paddles)
    s << "  - {link: " << quote(pd.link) << (pd.label.empty() ? std::string() : ", label: " + quote(pd.label))
      << ", distance: " << n(pd.distance) << ", stiffness: " << n(pd.stiffness)
      << ", damping: " << n(pd.damping) << (std::isnan(pd.radius) ? std::string() : ", radius: " + n(pd.radius))
      << (pd.pitch_stiffness > 0.0 ? ", pitch_stiffness: " + n(pd.pitch_stiffness) : std::string())
      << "}\n";
  s << "model:\n"
    << "  gravity_form: " << limb::to_string(c.model.gravity_form) << "\n"
    << "  mass_scale: " << n(c.model.mass_scale) << "\n"
    << "  length_scale: " << n(c.model.length_scale) << "\n"
    << "  passive_moments: "
    << (!derived && !c.model.passive_moments_given ? std::string("human") : limb::to_string(c.model.passive_moments))
    << "\n";
  if (derived || c.model.passive_scale_given) s << "  passive_scale: " << n(c.model.passive_scale) << "\n";
  else s << "  # passive_scale: human.passive_scale\n";
  if (c.model.tissue) s << "  tissue: true\n";
  return s.str();
}

}  // namespace

std::string dump_config(const Config& config) { return dump(config, true); }
std::string dump_base_config(const Config& config) { return dump(config, false); }

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return hash_text(bytes.str());
}

std::string config_identity(const Config& config) {
  Config named = config;
  named.scene.model = "digest:" + scene_source(config).digest;
  return dump_config(named);
}

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace limbmpc::experiment
