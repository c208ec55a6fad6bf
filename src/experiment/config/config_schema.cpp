#include "experiment/config/config_schema.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include "common/number_format.hpp"
#include "experiment/config/tissue.hpp"
#include "limb/body_presets.hpp"
#include "sim/limb_fields.hpp"

namespace limbmpc::experiment {
namespace {

using schema::Value;
using yaml::Range;

// A number as a resolved config writes it (.inf, -.inf, .nan, else the
// shortest decimal that reads back exactly).
std::string num(double v) { return schema::yaml_text(Value(v)); }

template <typename T>
std::string number_list(const T& v) {
  std::string out = "[";
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(v.size()); ++k) {
    if (k > 0) out += ", ";
    out += num(v[k]);
  }
  return out + "]";
}

// The member a chain of member pointers reaches: member_at(c, &Config::scene, &SceneConfig::timestep).
template <typename Object, typename Member, typename... Rest>
auto& member_at(Object& object, Member member, Rest... rest) {
  if constexpr (sizeof...(Rest) == 0) return object.*member;
  else return member_at(object.*member, rest...);
}

// A scalar key stored as it is in a Config member.
template <typename... Path>
ConfigKey member(std::string section, schema::Key key, Path... path) {
  ConfigKey k;
  k.section = std::move(section);
  k.key = std::move(key);
  k.get = [=](const Config& c) { return schema::to_value(member_at(const_cast<Config&>(c), path...)); };
  k.set = [=](Config& c, const Value& v) {
    auto& f = member_at(c, path...);
    f = schema::from_value<std::decay_t<decltype(f)>>(v);
  };
  return k;
}

// Placeholders: every scalar key's default is set from a default Config below.
schema::Key num_key(std::string name, Range range, std::string doc) {
  return schema::number(std::move(name), 0.0, range, std::move(doc));
}
schema::Key int_key(std::string name, long long min, long long max, std::string doc) {
  return schema::integer(std::move(name), 0, min, max, std::move(doc));
}
schema::Key bool_key(std::string name, std::string doc) { return schema::boolean(std::move(name), false, std::move(doc)); }
schema::Key choice_key(std::string name, std::vector<std::string> choices, std::string doc) {
  return schema::choice(std::move(name), "", std::move(choices), std::move(doc));
}

// A word stored as an enum: to_text and from_text convert.
ConfigKey word(std::string section, schema::Key key, std::function<std::string(const Config&)> to_text,
               std::function<void(Config&, const std::string&)> from_text) {
  ConfigKey k;
  k.section = std::move(section);
  k.key = std::move(key);
  k.get = [to_text](const Config& c) { return Value(to_text(c)); };
  k.set = [from_text](Config& c, const Value& v) { from_text(c, std::get<std::string>(v)); };
  return k;
}

// A structured key: its row of the table, and how it is written.
ConfigKey structured(std::string section, std::string name, std::string default_text, std::string accepts,
                     std::string doc, std::function<void(std::ostream&, const Config&, bool)> write) {
  ConfigKey k;
  k.section = std::move(section);
  k.key = schema::text(std::move(name), "", std::move(doc));
  k.default_text = std::move(default_text);
  k.accepts_text = std::move(accepts);
  k.write = std::move(write);
  return k;
}

ConfigKey shown_when(ConfigKey k, std::function<bool(const Config&, bool)> when) {
  k.shown = std::move(when);
  return k;
}
ConfigKey quoted(ConfigKey k) {
  k.quoted = true;
  return k;
}
ConfigKey by_section(ConfigKey k) {
  k.read_by_section = true;
  return k;
}

bool filter_on(const Config& c, bool) { return c.sensing.angle_filter != sim::AngleFilterKind::none; }
bool tissue_on(const Config& c, bool) { return c.human.tissue != TissueState::none; }

std::vector<ConfigKey> make_keys() {
  std::vector<ConfigKey> keys;
  const auto add = [&keys](ConfigKey k) { keys.push_back(std::move(k)); };
  const std::vector<std::string> passive_models = {"none", "riener_edrich", "andersen"};

  // Only a limb other than the paper's is written: a leg config's text (and
  // so its hash and trial ids) is what it was before limbs had a name.
  add(shown_when(structured("", "limb", "right_leg", "one of " + sim::limb_names() + ", or a .limb.yaml file",
                            "the limb the robot moves (models/<limb>.limb.yaml): its scene, the controller's nominal "
                            "links, and the defaults of paddles, protocol.start, protocol.goal and the joint limits; "
                            "`limb: {name: ..., links: [...]}` gives the links too",
                            [](std::ostream& s, const Config& c, bool) { s << "limb: " << c.limb << "\n"; }),
                 [](const Config& c, bool) { return c.limb != sim::right_leg().name; }));

  add(quoted(member("scene", schema::text("model", "", "MJCF file, relative to the config file (only with human.preset: "
                                                       "paper_ragdoll: a generated body is its own scene); \"\": the "
                                                       "limb's built-in scene"),
                    &Config::scene, &SceneConfig::model)));
  add(member("scene", num_key("timestep", Range{1e-5, 0.01}, "s (1 kHz physics)"), &Config::scene,
             &SceneConfig::timestep));
  add(member("scene", num_key("paddle_hinge_damping", Range::non_negative(), "N m s/rad on each paddle's hinge (Eq. 24)"),
             &Config::scene, &SceneConfig::paddle_hinge_damping));
  add(member("scene", int_key("noslip_iterations", -1, 1000, "MuJoCo's noslip solver passes; -1 keeps the scene file's"),
             &Config::scene, &SceneConfig::noslip_iterations));

  {
    ConfigKey type = quoted(member("controller",
                                   choice_key("type", {}, "the controller (docs/controllers.md), or one registered at run time"),
                                   &Config::controller, &ControllerConfig::type));
    type.choices_now = mpc::controller_names;
    add(type);
  }
  add(member("controller", num_key("rate_hz", Range{0.1, 1000.0}, "MPC steps per second of simulated time"),
             &Config::controller, &ControllerConfig::rate_hz));
  for (const auto& [name, ptr, eq] : {std::tuple{"alpha", &mpc::CostWeights::alpha, "Eq. 7: weight of the joint-angle tracking error"},
                                      std::tuple{"beta", &mpc::CostWeights::beta, "Eq. 8: weight of each contact's force magnitude"},
                                      std::tuple{"gamma", &mpc::CostWeights::gamma, "Eq. 9: weight of the normal-force difference of each pair of contacts"}}) {
    ConfigKey k = member("controller.weights", num_key(name, Range::non_negative(), eq), &Config::controller,
                         &ControllerConfig::mpc, &mpc::MpcParams::weights, ptr);
    k.flow = true;
    add(k);
  }
  add(structured("controller.limits", "<joint>", "the limb file's", "[min, max] rad, min <= max, each in [-10, 10]",
                 "Eq. 10, one key per joint named as the limb names it (the leg: hip = thigh from horizontal, knee = "
                 "shank relative to thigh; the arm: shoulder, elbow)",
                 [](std::ostream& s, const Config& c, bool) {
                   const sim::LimbDescription& limb = limb_description(c);
                   for (int k = 0; k < limb.link_count(); ++k) {
                     const auto& [lo, hi] = c.controller.mpc.limits.joint[k];
                     s << "    " << limb.links[k].joint_name << ": [" << num(lo) << ", " << num(hi) << "]\n";
                   }
                 }));
  const auto limit = [&](const char* name, double mpc::QpLimits::*ptr, Range range, const char* doc) {
    add(member("controller.limits", num_key(name, range, doc), &Config::controller, &ControllerConfig::mpc,
               &mpc::MpcParams::limits, ptr));
  };
  limit("step", &mpc::QpLimits::step, Range::positive(), "m per coordinate per step (Eq. 11)");
  limit("mu", &mpc::QpLimits::mu, Range::non_negative(), "friction the controller assumes (Eq. 12)");
  limit("f_break", &mpc::QpLimits::f_break, Range::non_negative(),
        "N, the least normal force (Eq. 13); below f_discomfort");
  limit("f_discomfort", &mpc::QpLimits::f_discomfort, Range::positive(),
        "N, the largest normal force (Eq. 13; the authors' code had 1000)");
  add(word("controller", choice_key("solver", {"active_set", "nlopt"}, "the QP solver: the in-house active set or NLopt's SLSQP"),
           [](const Config& c) { return qp::to_string(c.controller.mpc.backend); },
           [](Config& c, const std::string& v) { c.controller.mpc.backend = qp::parse_backend(v); }));
  add(member("controller", bool_key("soft_mode", "solve the elastic QP when the hard one is infeasible (step limits stay hard)"),
             &Config::controller, &ControllerConfig::mpc, &mpc::MpcParams::soft_mode));
  add(member("controller", bool_key("geometric_stiffness", "keep the -d(J^T)/dq f term Eq. 17 drops"),
             &Config::controller, &ControllerConfig::mpc, &mpc::MpcParams::geometric_stiffness));
  // A fixed line: velocity_mpc's gain was this shared key (3 per step)
  // before controllers had options of their own, and every resolved config
  // carried it; kept so that their text, hashes and trial ids stay as they
  // were. It holds no option (config.cpp reads only this value).
  add(structured("controller", "velocity_gain", "3", "3",
                 "a fixed line of every resolved config, read only as 3 (it was velocity_mpc's gain per step); "
                 "the gain is now controller.velocity_mpc.velocity_gain, per second",
                 [](std::ostream& s, const Config&, bool) { s << "  velocity_gain: 3\n"; }));
  {
    ConfigKey settle = quoted(member("controller",
                                     choice_key("settle", {}, "the controller that brings a limb that settled away from "
                                                              "protocol.start there, with the true limb's model"),
                                     &Config::controller, &ControllerConfig::settle));
    settle.choices_now = mpc::controller_names;
    settle.shown = [](const Config& c, bool) {
      static const ControllerConfig defaults;
      return c.controller.settle != defaults.settle;
    };
    add(settle);
  }
  // The options of the controllers in use (no other controller's), where
  // they differ from their defaults: the configs (and hashes) from before
  // they existed stay as they were. An option's default is part of its
  // controller, as its code is.
  add(structured("controller", "<controller>.<option>", "each option's", "see \"Controller options\"",
                 "the options of controller.type and controller.settle, in the section named after each; a section "
                 "of another controller is refused",
                 [](std::ostream& s, const Config& c, bool) {
                   std::vector<std::string> used = {c.controller.type};
                   if (c.controller.settle != c.controller.type) used.push_back(c.controller.settle);
                   for (const std::string& name : used) {
                     const mpc::ControllerOptions values = c.controller.options_of(name);
                     const mpc::ControllerOptions defaults = mpc::resolve_options(name, {});
                     std::string lines;
                     for (const schema::Key& key : mpc::controller_options(name)) {
                       if (values.at(key.name) == defaults.at(key.name)) continue;
                       const std::string text = schema::yaml_text(values.at(key.name));
                       lines += "    " + key.name + ": " + (key.type == schema::Type::text ? schema::quoted(text) : text) + "\n";
                     }
                     if (!lines.empty()) s << "  " << name << ":\n" << lines;
                   }
                 }));
  add(member("controller", int_key("infeasible_streak", 1, 1000000, "this many non-hard steps in a row end the trial"),
             &Config::controller, &ControllerConfig::infeasible_streak));

  add(member("sensing", num_key("angle_noise", Range::non_negative(), "rad: sigma of the Gaussian noise on each joint-angle sample"),
             &Config::sensing, &SensingConfig::angle_noise));
  add(member("sensing", num_key("force_noise", Range::non_negative(), "N: sigma of the noise on each force-component sample"),
             &Config::sensing, &SensingConfig::force_noise));
  add(structured("sensing", "angle_bias", "[]", "[] or one number per joint, each in [-1, 1]",
                 "rad: a constant bias on each joint angle the controller reads",
                 [](std::ostream& s, const Config& c, bool) { s << "  angle_bias: " << number_list(c.sensing.angle_bias) << "\n"; }));
  add(structured("sensing", "force_bias", "[]", "[] or one number per force component (x, z per paddle), each in [-1000, 1000]",
                 "N: a constant bias on each force component the controller reads",
                 [](std::ostream& s, const Config& c, bool) { s << "  force_bias: " << number_list(c.sensing.force_bias) << "\n"; }));
  add(member("sensing", num_key("latency", Range{0.0, 10.0}, "s between a sample and the controller, rounded to whole physics steps"),
             &Config::sensing, &SensingConfig::latency));
  add(member("sensing", num_key("force_filter_hz", Range::non_negative(), "Hz: cut-off of a first-order low-pass on the forces; 0: none"),
             &Config::sensing, &SensingConfig::force_filter_hz));
  add(member("sensing", int_key("seed", 0, INT_MAX, "the noise's seed; the same seed gives the same bytes"), &Config::sensing,
             &SensingConfig::seed));
  // The angle filter's keys only when it is on (the hashes from before it existed).
  add(shown_when(word("sensing",
                      choice_key("angle_filter", {"none", "lowpass", "kalman"},
                                 "the joint-angle estimator whose estimate the controller and the protocol's decisions get "
                                 "(docs/tissue-and-sensing.md)"),
                      [](const Config& c) { return sim::to_string(c.sensing.angle_filter); },
                      [](Config& c, const std::string& v) { sim::parse_angle_filter(v, c.sensing.angle_filter); }),
                 filter_on));
  add(shown_when(member("sensing", num_key("angle_filter_hz", Range{1e-3, 1e4}, "Hz, the lowpass filter's cut-off"),
                        &Config::sensing, &SensingConfig::angle_filter_hz),
                 filter_on));
  add(shown_when(member("sensing",
                        num_key("kalman_process_noise", Range{1e-9, 100.0},
                                "rad/sqrt(s): how far the joints wander from the commanded motion (the kalman filter; its "
                                "measurement noise is angle_noise)"),
                        &Config::sensing, &SensingConfig::kalman_process_noise),
                 filter_on));

  add(structured("protocol", "start", "the limb file's (the leg: " + number_list(sim::right_leg().start) + ")",
                 "one angle per link, rad, each in [-3.2, 3.2]",
                 "rad: each link from horizontal where the trial starts",
                 [](std::ostream& s, const Config& c, bool) { s << "  start: " << number_list(c.protocol.start) << "\n"; }));
  add(structured("protocol", "goal", "the limb file's (the leg: " + number_list(sim::right_leg().goal) + ", Goal 1)",
                 "one angle per link, rad, each in [-3.2, 3.2]",
                 "rad: the goal pose; one within q_thresh_goal of the start is refused (T would be 0)",
                 [](std::ostream& s, const Config& c, bool) { s << "  goal: " << number_list(c.protocol.goal) << "\n"; }));
  const auto protocol = [&](schema::Key key, auto... path) { add(member("protocol", std::move(key), &Config::protocol, path...)); };
  protocol(num_key("q_step", Range{1e-4, 1.0}, "rad, the largest step between waypoints (Sec. IV-B)"),
           &ProtocolConfig::trajectory, &mpc::TrajectoryParams::q_step);
  protocol(num_key("q_thresh", Range::positive(), "rad, to advance past a waypoint (Sec. IV-B)"), &ProtocolConfig::trajectory,
           &mpc::TrajectoryParams::q_thresh);
  protocol(num_key("q_thresh_goal", Range::positive(), "rad, to reach the goal (the authors' code used 0.005)"),
           &ProtocolConfig::trajectory, &mpc::TrajectoryParams::q_thresh_goal);
  protocol(num_key("hold_time", Range::non_negative(),
                   "s within q_thresh_goal that ends a movement; a hold not completed within cap_factor x this ends anyway"),
           &ProtocolConfig::hold_time);
  protocol(num_key("settle_time", Range::non_negative(), "s of passive hold after the paddles are placed"),
           &ProtocolConfig::settle_time);
  protocol(num_key("speed", Range::positive(), "rad/s: allowed time T = max|goal - start| / speed (Sec. IV-E)"),
           &ProtocolConfig::speed);
  protocol(num_key("cap_factor", Range{1.0, 100.0}, "a movement not finished after this x T ends the trial"),
           &ProtocolConfig::cap_factor);
  protocol(choice_key("path", {"straight", "planned"},
                      "straight (the paper's joint-space line) or planned (a shortest path around the platform)"),
           &ProtocolConfig::path);
  protocol(num_key("clearance_margin", Range{0.0, 0.2}, "m a planned path keeps between the limb and the platform"),
           &ProtocolConfig::clearance_margin);
  protocol(bool_key("skip_unreachable", "report a goal whose pose puts the limb into the platform and do not run it"),
           &ProtocolConfig::skip_unreachable);

  add(member("metrics", num_key("max_slip", Range::positive(), "m; more slip on any paddle is a failure"), &Config::metrics,
             &MetricsConfig::max_slip));
  add(member("metrics", num_key("lost_contact_time", Range::positive(), "s without contact on a paddle that ends the trial"),
             &Config::metrics, &MetricsConfig::lost_contact_time));
  add(shown_when(member("output",
                        num_key("trace_hz", Range::non_negative(),
                                "rows per second of trace.csv, the physics-rate record of a trial; 0: none; at most 1 / "
                                "scene.timestep"),
                        &Config::output, &OutputConfig::trace_hz),
                 [](const Config& c, bool) {
                   static const OutputConfig defaults;
                   return c.output.trace_hz != defaults.trace_hz;
                 }));

  {
    std::vector<std::string> presets = {limb::kPaperRagdoll};
    for (const auto& p : limb::body_presets()) presets.push_back(p.name);
    add(by_section(shown_when(member("human", choice_key("preset", presets, "the simulated person: the paper's body, or a "
                                                                             "generated one (configs/README.md, \"Bodies\")"),
                                     &Config::human, &HumanConfig::preset),
                              [](const Config& c, bool) { return !c.human.preset.empty(); })));
  }
  // A named preset's size follows from its name: a resolved sweep base that
  // spelled it out would turn an option's other preset into a custom body.
  const auto body_size = [](const Config& c, bool derived) {
    return !c.human.is_paper_ragdoll() && (derived || c.human.preset.empty());
  };
  const auto preset_size = [](ConfigKey k) {
    k.default_text = "the preset's";
    return k;
  };
  add(by_section(shown_when(preset_size(word("human", choice_key("sex", {"male", "female"}, "a generated body of this sex (with stature and mass, or over a preset)"),
                                 [](const Config& c) { return limb::to_string(c.human.sex); },
                                 [](Config& c, const std::string& v) { c.human.sex = v == "male" ? limb::Sex::male : limb::Sex::female; })),
                            body_size)));
  add(by_section(shown_when(preset_size(member("human", num_key("stature", Range::closed(kMinStature, kMaxStature), "m, of a generated body"),
                                   &Config::human, &HumanConfig::stature)),
                            body_size)));
  add(by_section(shown_when(preset_size(member("human", num_key("mass", Range::closed(kMinMass, kMaxMass), "kg, of a generated body"),
                                   &Config::human, &HumanConfig::mass)),
                            body_size)));
  add(word("human", choice_key("passive_moments", passive_models,
                               "passive joint moments MuJoCo applies at the hip, knee and ankle (the leg only)"),
           [](const Config& c) { return limb::to_string(c.human.passive_moments); },
           [](Config& c, const std::string& v) { c.human.passive_moments = *limb::parse_passive_model(v); }));
  add(member("human", num_key("passive_scale", Range{0.0, 10.0}, "times those moments (1: the healthy adults they were fitted to)"),
             &Config::human, &HumanConfig::passive_scale));
  add(shown_when(word("human", choice_key("tissue", {"none", "relaxed", "tensed"},
                                          "soft tissue between each paddle and the limb (configs/README.md, \"Soft tissue\")"),
                      [](const Config& c) { return std::string(to_string(c.human.tissue)); },
                      [](Config& c, const std::string& v) { parse_tissue(v, c.human.tissue); }),
                 tissue_on));
  add(shown_when(member("human", num_key("tissue_scale", Range{1e-3, 1e3}, "times the tissue's stiffness and damping"),
                        &Config::human, &HumanConfig::tissue_scale),
                 tissue_on));

  add(member("leg", num_key("gravity", Range::non_negative(), "m/s^2, world and controller (the authors' code used 9.8)"),
             &Config::leg, &LegConfig::gravity));
  add(structured("leg", "links", "the person's nominal limb", "a list of {name, length, mass, radius, com_fraction, reach}",
                 "the links the controller's model is built from, one per link of the limb (also limb.links)",
                 [](std::ostream& s, const Config& c, bool derived) {
                   const bool links = derived || c.leg.links_given;
                   if (!links) {
                     s << "  # links: the person's nominal " << limb_description(c).noun << " (human)\n";
                     return;
                   }
                   s << "  links:\n";
                   for (const auto& l : c.leg.links) s << "    - " << schema::flow_text(link_keys(), l) << "\n";
                 }));
  add(structured("", "paddles", "the limb file's",
                 "a list of {link, label, distance, stiffness, damping, radius, pitch_stiffness}, one per paddle of the scene",
                 "one impedance paddle each (Eq. 23); k h^2 + c h <= the paddle's 1 kg (configs/README.md)",
                 [](std::ostream& s, const Config& c, bool) {
                   s << "paddles:\n";
                   for (const auto& pd : c.paddles) s << "  - " << schema::flow_text(paddle_keys(), pd) << "\n";
                 }));

  add(word("model", choice_key("gravity_form", {"paper_eq20", "energy_gradient"},
                               "paper_eq20 (Eq. 20 as printed) or energy_gradient (docs/limb-model.md)"),
           [](const Config& c) { return limb::to_string(c.model.gravity_form); },
           [](Config& c, const std::string& v) {
             c.model.gravity_form = v == "paper_eq20" ? limb::GravityForm::paper_eq20 : limb::GravityForm::energy_gradient;
           }));
  add(member("model", num_key("mass_scale", Range::positive(), "the controller's link masses = the limb's x this (model error)"),
             &Config::model, &ModelConfig::mass_scale));
  add(member("model", num_key("length_scale", Range::positive(), "the controller's link lengths = the limb's x this"),
             &Config::model, &ModelConfig::length_scale));
  add(structured("model", "passive_moments", "human", "human, none, riener_edrich or andersen",
                 "h(q) of the controller's model (Eq. 5 and 17): human = the simulated person's human.passive_moments",
                 [](std::ostream& s, const Config& c, bool derived) {
                   s << "  passive_moments: "
                     << (!derived && !c.model.passive_moments_given ? std::string("human")
                                                                    : limb::to_string(c.model.passive_moments))
                     << "\n";
                 }));
  add(structured("model", "passive_scale", "human.passive_scale", "number in [0, 10]", "the scale of the model's h(q)",
                 [](std::ostream& s, const Config& c, bool derived) {
                   if (derived || c.model.passive_scale_given) s << "  passive_scale: " << num(c.model.passive_scale) << "\n";
                   else s << "  # passive_scale: human.passive_scale\n";
                 }));
  add(shown_when(member("model", bool_key("tissue", "the model knows the tissue: each contact's K is the paddle's in "
                                                    "series with the tissue's (needs human.tissue)"),
                        &Config::model, &ModelConfig::tissue),
                 [](const Config& c, bool) { return c.model.tissue; }));

  // Every scalar key's default is the Config's own.
  const Config defaults;
  for (ConfigKey& k : keys)
    if (k.get) k.key.default_value = k.get(defaults);
  return keys;
}

int depth(const std::string& section) {
  if (section.empty()) return 0;
  int d = 1;
  for (const char c : section) d += c == '.';
  return d;
}

std::vector<std::string> parts(const std::string& section) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (!section.empty()) {
    const auto dot = section.find('.', at);
    out.push_back(section.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
    if (dot == std::string::npos) break;
    at = dot + 1;
  }
  return out;
}

std::string value_text(const ConfigKey& k, const Config& c) {
  const std::string text = schema::yaml_text(k.get(c));
  return k.quoted ? schema::quoted(text) : text;
}

}  // namespace

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = make_keys();
  return keys;
}
const std::vector<schema::Field<PaddleConfig>>& paddle_keys() {
  static const std::vector<schema::Field<PaddleConfig>> keys = sim::paddle_fields<PaddleConfig>();
  return keys;
}
const std::vector<schema::Field<limb::LinkParams>>& link_keys() {
  static const std::vector<schema::Field<limb::LinkParams>> keys = sim::link_fields();
  return keys;
}

void read_section_keys(yaml::Reader& reader, const std::string& section, Config& config) {
  for (const ConfigKey& k : config_keys()) {
    if (k.section != section || k.structured() || k.read_by_section) continue;
    schema::Key key = k.key;
    if (k.choices_now) key.choices = k.choices_now();
    Value v = k.get(config);
    schema::read(reader, key, v);
    k.set(config, v);
  }
}

void write_config_keys(std::ostream& s, const Config& c, bool derived) {
  const std::vector<ConfigKey>& keys = config_keys();
  std::vector<std::string> open;  // the sections whose header is written, outermost first
  const auto open_section = [&](const std::vector<std::string>& want) {
    std::size_t common = 0;
    while (common < open.size() && common < want.size() && open[common] == want[common]) ++common;
    open.resize(common);
    for (std::size_t d = common; d < want.size(); ++d) {
      s << std::string(2 * d, ' ') << want[d] << ":\n";
      open.push_back(want[d]);
    }
  };
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const ConfigKey& k = keys[i];
    if (k.shown && !k.shown(c, derived)) continue;
    std::vector<std::string> section = parts(k.section);
    if (k.flow) {
      // The section on one line, under its parent.
      const std::string name = section.back();
      section.pop_back();
      open_section(section);
      s << std::string(2 * section.size(), ' ') << name << ": {";
      std::size_t j = i;
      for (; j < keys.size() && keys[j].section == k.section && keys[j].flow; ++j)
        s << (j > i ? ", " : "") << keys[j].key.name << ": " << value_text(keys[j], c);
      s << "}\n";
      i = j - 1;
      continue;
    }
    open_section(section);
    if (k.write) k.write(s, c, derived);
    else s << std::string(2 * depth(k.section), ' ') << k.key.name << ": " << value_text(k, c) << "\n";
  }
}

namespace {

// A row: a value in backticks, prose ("the limb file's") as it is.
std::string row(const std::string& path, const std::string& value, const std::string& prose, const std::string& accepts,
                const std::string& doc) {
  const std::string def = !prose.empty() ? prose : value.empty() ? std::string("\"\"") : "`" + schema::cell(value) + "`";
  return "| `" + path + "` | " + def + " | " + schema::cell(accepts) + " | " + schema::cell(doc) + " |\n";
}

template <typename Item>
std::string item_rows(const std::string& prefix, const std::vector<schema::Field<Item>>& keys) {
  std::string out;
  for (const schema::Field<Item>& k : keys)
    out += row(prefix + k.key.name, schema::yaml_text(k.key.default_value), k.default_text, schema::accepts(k.key), k.key.doc);
  return out;
}

}  // namespace

std::string config_key_table() {
  std::string out = "| key | default | accepts | meaning |\n|---|---|---|---|\n";
  for (const ConfigKey& k : config_keys()) {
    schema::Key key = k.key;
    if (k.choices_now) key.choices = k.choices_now();
    const std::string value = k.structured() ? "" : schema::yaml_text(key.default_value);
    const std::string accepts = k.structured() ? k.accepts_text : schema::accepts(key);
    out += row(k.path(), value, k.default_text, accepts, key.doc);
    if (k.path() == "leg.links") out += item_rows("leg.links[].", link_keys());
    if (k.path() == "paddles") out += item_rows("paddles[].", paddle_keys());
  }
  return out;
}

}  // namespace limbmpc::experiment
