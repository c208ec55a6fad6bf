#include "experiment/config/config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <tuple>

#include "common/number_format.hpp"
#include "common/schema.hpp"
#include "common/yaml_reader.hpp"
#include "mpc/limb_controller.hpp"
#include "experiment/config/config_dump.hpp"
#include "experiment/config/config_schema.hpp"
#include "limb/planar_leg_passive.hpp"
#include "sim/scene.hpp"

namespace limbmpc::experiment {
namespace {

using yaml::Range;
using yaml::Reader;

// See read_controller.
constexpr double kLegacyVelocityGain = 3.0;

// The controller's links and gravity, from `leg` or from the mapping form of
// `limb` (read twice when both are there: the links are given once).
void read_leg(Reader r, Config& config, const sim::LimbDescription& limb, bool again = false) {
  LegConfig& leg = config.leg;
  const HumanConfig& human = config.human;
  read_section_keys(r, "leg", config);  // gravity, in leg or in the mapping form of limb
  if (!r.has("links") && !again) leg.links = nominal_links(human, limb);
  leg.links_given = leg.links_given || r.has("links");
  if (r.has("links")) {
    leg.links.clear();
    for (Reader item : r.list_of_maps("links")) {
      limb::LinkParams link;
      schema::read_fields(item, link_keys(), link);
      if (link.name.empty()) item.fail("name", "every link needs a name");
      for (const auto& other : leg.links)
        if (other.name == link.name) item.fail("name", "link name '" + link.name + "' is used twice");
      item.done();  // a misspelt key explains a missing one, so report it first
      if (!(link.length > 0.0)) item.fail("length", "is required and must be > 0");
      if (!(link.mass > 0.0)) item.fail("mass", "is required and must be > 0");
      leg.links.push_back(link);
    }
    if (leg.links.empty()) r.fail("links", "needs at least one link");
    if (static_cast<int>(leg.links.size()) != limb.link_count())
      r.fail("links", "the " + limb.name + " has " + std::to_string(limb.link_count()) + " links (" +
                          limb.link_list() + "); " + std::to_string(leg.links.size()) + " were given");
  } else {
    r.raw("links");
  }
  r.done();
}

int link_index(const std::vector<limb::LinkParams>& links, const std::string& name) {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].name == name) return static_cast<int>(k);
  return -1;
}

void read_paddles(Reader& top, const LegConfig& leg, const sim::LimbDescription& limb,
                  std::vector<PaddleConfig>& paddles) {
  if (!top.has("paddles")) {
    top.raw("paddles");
  } else {
    paddles.clear();
    for (Reader item : top.list_of_maps("paddles")) {
      PaddleConfig p;
      schema::read_fields(item, paddle_keys(), p);
      if (item.has("label") && !sim::valid_paddle_label(p.label))
        item.fail("label", "'" + p.label + "' is not a label (a lower-case letter, then letters, digits or '_')");
      item.done();
      const int k = link_index(leg.links, p.link);
      if (k < 0) item.fail("link", "names no link of leg.links ('" + p.link + "')");
      if (p.distance > leg.links[k].contact_reach())
        item.fail("distance", "lies beyond the end of link '" + p.link + "' (length " +
                                  std::to_string(leg.links[k].length) + " m)");
      paddles.push_back(p);
    }
    // The scene has one paddle body for each of the limb file's paddles.
    if (static_cast<int>(paddles.size()) != limb.paddle_count())
      top.fail("paddles", "the " + limb.name + "'s scene has " + std::to_string(limb.paddle_count()) +
                              " paddles; " + std::to_string(paddles.size()) + " were given");
  }
  {
    std::vector<std::string> links, labels;
    for (const auto& p : paddles) links.push_back(p.link), labels.push_back(p.label);
    const std::vector<std::string> names = sim::paddle_labels(links, labels);
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (names[i] == names[j])
          top.fail("paddles", "two paddles would both be called '" + names[i] + "': give one a label");
  }
  // The defaults name thigh and shank; a user-defined leg must keep them valid.
  for (const auto& p : paddles) {
    const int k = link_index(leg.links, p.link);
    if (k < 0 || p.distance > leg.links[k].contact_reach())
      top.fail("paddles", "paddle on '" + p.link + "' does not fit leg.links; set paddles too");
  }
}

const std::vector<std::string> kPassiveNames = {"none", "riener_edrich", "andersen"};

// The paddle's spring and damper are applied as forces (qfrc_applied), so
// MuJoCo's semi-implicit Euler integrates them explicitly: for a mass m on
// a spring k and damper c with timestep h,
//   v' = v + h (-k x - c v) / m,  x' = x + h v'
// has the matrix [[1 - k h^2/m, 1 - c h/m], [-k h^2/m, 1 - c h/m]] in
// (x, h v): trace 2 - (k h^2 + c h)/m, determinant 1 - c h/m, and the Jury
// conditions give stability iff  k h^2 + 2 c h < 4 m  (c = 0: h < 2/sqrt(k/m)).
// With a safety factor of 2 on the timestep (the bound holding for 2h),
// limbmpc asks for  k h^2 + c h <= m.  The free paddle is the worst case:
// in contact the leg's mass adds to it. m is the paddle's mass, 1 kg in
// every scene limbmpc ships or generates (models/*.xml, sim/human_scene.cpp).
constexpr double kPaddleMass = 1.0;  // kg

void check_paddle_stability(const YAML::Node& root, const std::string& file, const Config& config) {
  const double h = config.scene.timestep, m = kPaddleMass;
  for (std::size_t i = 0; i < config.paddles.size(); ++i) {
    const PaddleConfig& p = config.paddles[i];
    if (p.stiffness * h * h + p.damping * h <= m) continue;
    char bound[64];
    std::snprintf(bound, sizeof bound, "%.3g", std::max(0.0, (m - p.damping * h) / (h * h)));
    const std::string why =
        "too stiff for the explicit integrator: a " + format_number(m) + " kg paddle with stiffness " +
        format_number(p.stiffness) + " N/m and damping " + format_number(p.damping) + " N s/m at timestep " +
        format_number(h) + " s needs k h^2 + c h <= m (its stability limit k h^2 + 2 c h < 4 m at twice the timestep), " +
        "so stiffness <= " + bound + " N/m here";
    // Blame what the config set: the paddle's key, else the timestep.
    const std::string item = "paddles[" + std::to_string(i) + "]";
    const YAML::Node list = root["paddles"];
    if (list.IsSequence() && i < list.size() && list[i].IsMap()) {
      Reader r(list[i], file, item);
      const bool spring = p.stiffness * h * h >= p.damping * h;
      if (r.has(spring ? "stiffness" : "damping")) r.fail(spring ? "stiffness" : "damping", why);
      if (r.has(spring ? "damping" : "stiffness")) r.fail(spring ? "damping" : "stiffness", why);
    }
    if (root["scene"].IsMap() && root["scene"]["timestep"].IsDefined()) Reader(root["scene"], file, "scene").fail("timestep", why);
    throw yaml::ConfigError(file + ": " + item + ": " + why);
  }
}

void read_model(Reader r, Config& config) {
  ModelConfig& model = config.model;
  const HumanConfig& human = config.human;
  const LegConfig& leg = config.leg;
  read_section_keys(r, "model", config);
  // h(q) follows the simulated human unless given ("human" says so explicitly).
  std::string passive = "human";
  std::vector<std::string> choices = kPassiveNames;
  choices.insert(choices.begin(), "human");
  r.read_choice("passive_moments", passive, choices);
  model.passive_moments = passive == "human" ? human.passive_moments : *limb::parse_passive_model(passive);
  model.passive_moments_given = passive != "human";
  model.passive_scale = human.passive_scale;
  model.passive_scale_given = r.has("passive_scale");
  r.read("passive_scale", model.passive_scale, Range{0.0, 10.0});
  // The controller's leg is the world's scaled, and must be a leg too:
  // mass_scale 1e308 passed the range check and overflowed to an infinite mass.
  for (const auto& link : leg.links) {
    for (const auto& [key, what, value, scale] :
         {std::tuple{"mass_scale", "mass", link.mass, model.mass_scale},
          std::tuple{"length_scale", "length", link.length, model.length_scale}}) {
      const double scaled = value * scale;
      if (!(std::isfinite(scaled) && scaled > 0.0))
        r.fail(key, std::string("gives link '") + link.name + "' the " + what + " " +
                        (std::isfinite(scaled) ? format_number(scaled) : "inf") + " (must be finite and > 0)");
    }
  }
  r.done();
}

void read_human(Reader r, Config& config) {
  HumanConfig& human = config.human;
  const SceneConfig& scene = config.scene;
  std::vector<std::string> presets = {limb::kPaperRagdoll};
  for (const auto& p : limb::body_presets()) presets.push_back(p.name);
  const bool named = r.has("preset");
  r.read_choice("preset", human.preset, presets);
  std::string sex;
  double stature = 0.0, mass = 0.0;
  if (r.has("sex")) {
    sex = "male";
    r.read_choice("sex", sex, {"male", "female"});
  } else {
    r.raw("sex");
  }
  r.read("stature", stature, Range::closed(kMinStature, kMaxStature));
  r.read("mass", mass, Range::closed(kMinMass, kMaxMass));
  // passive_moments, passive_scale, tissue and tissue_scale (a stiffness
  // scale: finite and > 0, since a negative or infinite stiffness is no tissue).
  read_section_keys(r, "human", config);
  r.done();
  const bool given = !sex.empty() || stature > 0.0 || mass > 0.0;
  if (given && named && human.is_paper_ragdoll())
    r.fail("preset", "paper_ragdoll is the paper's fixed body; sex, stature and mass need a generated preset or none");
  if (const auto preset = limb::find_body_preset(human.preset)) {
    human.sex = preset->sex;
    human.stature = preset->stature;
    human.mass = preset->mass;
  } else if (given) {
    if (sex.empty()) r.fail("sex", "is required with stature and mass (or choose a preset)");
    if (!(stature > 0.0)) r.fail("stature", "is required with sex and mass (or choose a preset)");
    if (!(mass > 0.0)) r.fail("mass", "is required with sex and stature (or choose a preset)");
  }
  if (given) {
    const HumanConfig before = human;
    if (!sex.empty()) human.sex = sex == "male" ? limb::Sex::male : limb::Sex::female;
    if (stature > 0.0) human.stature = stature;
    if (mass > 0.0) human.mass = mass;
    // A preset with other values is a body of its own.
    if (human.sex != before.sex || human.stature != before.stature || human.mass != before.mass || !named)
      human.preset.clear();
  }
  if (!human.is_paper_ragdoll() && !scene.model.empty())
    r.fail(named ? "preset" : "sex", "a generated body and scene.model (an MJCF file of its own) exclude each other");
}

void read_scene(Reader r, Config& config, const std::string& config_file) {
  SceneConfig& scene = config.scene;
  read_section_keys(r, "scene", config);
  // A NUL would end the path early for the operating system (and MuJoCo).
  if (scene.model.find('\0') != std::string::npos) r.fail("model", "the path contains a NUL character");
  if (!scene.model.empty() && !std::filesystem::path(scene.model).is_absolute()) {
    // Relative to the config file, so that a config and its model travel together.
    std::error_code ec;  // as below
    scene.model = std::filesystem::absolute(std::filesystem::path(config_file).parent_path() / scene.model, ec)
                      .lexically_normal()
                      .string();
    if (ec) r.fail("model", "cannot make the path absolute: " + ec.message());
  }
  if (!scene.model.empty()) {
    // error_code overloads: the throwing ones leak filesystem_error, e.g.
    // for a name longer than the system allows.
    std::error_code ec;
    const auto status = std::filesystem::status(scene.model, ec);
    if (!std::filesystem::exists(status)) r.fail("model", "no such file: " + scene.model);
    if (!std::filesystem::is_regular_file(status)) r.fail("model", "not a file: " + scene.model);
  }
  r.done();
}

void read_pair(Reader& r, const std::string& key, std::pair<double, double>& value) {
  std::vector<double> v = {value.first, value.second};
  r.read(key, v, 2, Range{-10.0, 10.0});
  if (v[0] > v[1]) r.fail(key, "minimum exceeds maximum");
  value = {v[0], v[1]};
}

void read_controller(Reader r, Config& config, const sim::LimbDescription& limb) {
  ControllerConfig& c = config.controller;
  // type, rate_hz, solver, soft_mode, geometric_stiffness, settle, infeasible_streak
  read_section_keys(r, "controller", config);
  Reader w = r.map("weights");
  read_section_keys(w, "controller.weights", config);
  w.done();
  Reader l = r.map("limits");
  for (int k = 0; k < limb.link_count(); ++k) read_pair(l, limb.links[k].joint_name, c.mpc.limits.joint[k]);
  read_section_keys(l, "controller.limits", config);
  if (c.mpc.limits.f_break >= c.mpc.limits.f_discomfort) l.fail("f_break", "must be below f_discomfort");
  l.done();
  // The key velocity_mpc's gain had before controllers had options of their
  // own: every resolved config still carries it at 3 (config_schema.cpp), so
  // that the ids of results from before stay as they were; it means nothing.
  if (r.has("velocity_gain")) {
    double legacy = kLegacyVelocityGain;
    r.read("velocity_gain", legacy);
    if (legacy != kLegacyVelocityGain)
      r.fail("velocity_gain", "is velocity_mpc's and tracking_mpc's own option now, in 1/s: write controller." +
                                  std::string(c.type == "tracking_mpc" ? "tracking_mpc" : "velocity_mpc") +
                                  ".velocity_gain (the former 3 per step at 3 Hz is 9); this key is read only as "
                                  "the fixed line 'velocity_gain: 3' of resolved configs");
  } else {
    r.raw("velocity_gain");
  }
  // Each controller's options, in the section named after it; a section of
  // a controller the config does not use is refused (its options would
  // change nothing, and a reader of the file would think they did).
  const std::vector<std::string> names = mpc::controller_names();
  c.options.clear();
  for (const std::string& name : names) {
    if (name != c.type && name != c.settle) {
      if (r.has(name))
        for (const auto& kv : r.node())
          if (kv.first.Scalar() == name)
            r.fail_node(kv.first, name,
                        "options of controller " + name + ", which this config does not use (controller.type is " +
                            c.type + ", controller.settle " + c.settle + ")");
      r.raw(name);
      continue;
    }
    Reader section = r.map(name);
    mpc::ControllerOptions values(mpc::controller_options(name));
    for (const schema::Key& key : mpc::controller_options(name)) {
      schema::Value v = values.at(key.name);
      schema::read(section, key, v);
      values.set(key.name, v);
    }
    section.done();
    c.options[name] = values;
  }
  r.done();
}

void read_protocol(Reader r, Config& config, bool check_movement, int joints) {
  ProtocolConfig& p = config.protocol;
  // One absolute angle per link of the limb.
  r.read("start", p.start, joints, Range{-3.2, 3.2});
  r.read("goal", p.goal, joints, Range{-3.2, 3.2});
  read_section_keys(r, "protocol", config);
  r.done();
  // A config that is one trial must move the leg (T would be 0); the base
  // of a sweep, a file laid over another or a stored trial need not.
  if (check_movement && !movement_problem(p).empty()) r.fail("goal", movement_problem(p));
}

void read_sensing(Reader r, Config& config, int joints, int force_components) {
  SensingConfig& s = config.sensing;
  read_section_keys(r, "sensing", config);
  // A bias list is empty (none) or has one entry per angle / force component.
  auto read_bias = [&r](const char* key, int size, double limit, auto& out) {
    std::vector<double> v;
    r.read(key, v, -1, Range{-limit, limit});
    if (!v.empty() && static_cast<int>(v.size()) != size)
      r.fail(key, "expected [] or " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    out = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  read_bias("angle_bias", joints, 1.0, s.angle_bias);
  read_bias("force_bias", force_components, 1000.0, s.force_bias);
  r.done();
}

void read_metrics(Reader r, Config& config) {
  read_section_keys(r, "metrics", config);
  r.done();
}

void read_output(Reader r, Config& config) {
  const OutputConfig& o = config.output;
  const SceneConfig& scene = config.scene;
  read_section_keys(r, "output", config);
  const double physics_hz = 1.0 / scene.timestep;
  // A row per physics step at most: a faster trace would repeat rows.
  if (o.trace_hz > physics_hz * (1.0 + 1e-9))
    r.fail("trace_hz", "is above the physics rate (" + format_number(physics_hz) + " Hz, scene.timestep " +
                           format_number(scene.timestep) + " s)");
  r.done();
}

Config read_config(const YAML::Node& root, const std::string& name, bool check_movement = true);

}  // namespace

Config read_config_node(const YAML::Node& root, const std::string& name, bool check_movement) {
  return read_config(root, name, check_movement);
}

std::string movement_problem(const ProtocolConfig& p) {
  // T = max|goal - start| / speed: a goal at the start has no time allowed
  // and no movement to judge.
  if (largest_joint_move(p) > p.trajectory.q_thresh_goal) return "";
  return "is within q_thresh_goal (" + format_number(p.trajectory.q_thresh_goal) +
         " rad) of the start pose: no movement to judge (its allowed time T would be 0)";
}

namespace {

Config read_config(const YAML::Node& root, const std::string& name, bool check_movement) {
  Config config;
  Reader top(root, name);
  // `limb` names a built-in limb or a limb file; as a mapping it also holds
  // the controller's links (limb: {name: right_leg, links: [...]}).
  const bool limb_map = root.IsMap() && root["limb"] && root["limb"].IsMap();
  Reader limb_section = limb_map ? top.map("limb") : Reader(YAML::Node(YAML::NodeType::Map), name, "limb");
  if (limb_map) limb_section.read("name", config.limb);
  else top.read("limb", config.limb);
  const YAML::Node limb_node = limb_map ? root["limb"]["name"] : root["limb"];
  const auto fail_limb = [&](const std::string& why) {
    if (limb_map) limb_section.fail("name", why);
    top.fail("limb", why);
  };
  if (config.limb.find('\0') != std::string::npos) fail_limb("the name contains a NUL character");
  if (is_limb_file(config.limb)) {
    // A limb file, relative to the config file like scene.model.
    std::error_code ec;
    if (!std::filesystem::path(config.limb).is_absolute() && limb_node && limb_node.Mark().line >= 0)
      config.limb = std::filesystem::absolute(std::filesystem::path(name).parent_path() / config.limb, ec)
                        .lexically_normal()
                        .string();
    const auto status = std::filesystem::status(config.limb, ec);
    if (!std::filesystem::is_regular_file(status)) fail_limb("no such limb file: " + config.limb);
  }
  if (sim::find_limb(config.limb) == nullptr)
    fail_limb("'" + config.limb + "' is not a limb limbmpc knows (" + sim::limb_names() + ", or a .limb.yaml file)");
  {
    const LimbDefaults d = limb_defaults(config.limb);
    config.paddles = d.paddles;
    config.protocol.start = d.start;
    config.protocol.goal = d.goal;
    config.controller.mpc.limits.joint = d.joint_limits;
  }
  const sim::LimbDescription& described = limb_description(config);
  read_scene(top.map("scene"), config, name);
  read_controller(top.map("controller"), config, described);
  // Bias lists have one entry per angle and per force component (x, z per paddle).
  read_sensing(top.map("sensing"), config, described.link_count(), 2 * described.paddle_count());
  read_protocol(top.map("protocol"), config, check_movement, described.link_count());
  read_metrics(top.map("metrics"), config);
  read_output(top.map("output"), config);
  top.raw("sweep");  // expanded by experiment/sweep, not part of one trial's config
  read_human(top.map("human"), config);
  if (!config.human.is_paper_ragdoll() && described.generated.empty())
    Reader(root["human"], name, "human")
        .fail(root["human"]["preset"] ? "preset" : "sex",
              "the " + described.name + " has no generated scene: only its own body (paper_ragdoll) runs");
  // The controller's links: limb.links, or leg.links as before.
  if (limb_map && limb_section.has("links") && top.has("leg") && root["leg"]["links"])
    limb_section.fail("links", "the links are given twice (leg.links too); keep one");
  if (limb_map) {
    read_leg(limb_section, config, described);
    top.raw("leg");
    if (top.has("leg")) read_leg(top.map("leg"), config, described, /*again=*/true);
  } else {
    read_leg(top.map("leg"), config, described);
  }
  read_paddles(top, config.leg, described, config.paddles);
  check_paddle_stability(root, name, config);
  read_model(top.map("model"), config);
  top.done();
  // Tissue has figures for the links the publications measured.
  if (config.human.tissue != TissueState::none)
    for (const auto& p : config.paddles)
      if (relaxed_tissue_stiffness(p.link) < 0.0)
        Reader(root["human"], name, "human")
            .fail("tissue", "no tissue stiffness is known for the " + p.link +
                                " (figures exist for the thigh, shank, upper arm and forearm)");
  if (config.model.tissue && config.human.tissue == TissueState::none)
    Reader(root["model"], name, "model").fail("tissue", "the person has no tissue (human.tissue: none)");
  // The passive models are of the leg's hip, knee and ankle: a limb that is
  // not that two-link leg (the arm, a three-link leg) has none.
  if (!described.leg_passive)
    for (const auto& [section, kind] : {std::pair{"human", config.human.passive_moments},
                                        std::pair{"model", config.model.passive_moments}})
      if (kind != limb::PassiveModelKind::none)
        Reader(root[section], name, section)
            .fail("passive_moments", "models the leg's hip, knee and ankle; the " + config.limb +
                                         " has no passive moment model (use none)");
  // Every check above should make these hold; if one is missing, the error
  // still names the file rather than surfacing when a trial starts.
  try {
    world_limb(config);
    controller_limb(config);
  } catch (const std::invalid_argument& e) {
    throw yaml::ConfigError(yaml::location(root, name) + ": <top>: the leg models are not valid: " + e.what());
  }
  return config;
}

limb::LimbParams limb_from(const Config& config, double mass_scale, double length_scale,
                           limb::GravityForm form, limb::PassiveModelKind passive, double passive_scale,
                           bool knows_tissue) {
  std::vector<std::string> paddle_links;
  for (const auto& paddle : config.paddles) paddle_links.push_back(paddle.link);
  const std::vector<sim::TissueSpring> tissue =
      knows_tissue ? tissue_springs(config.human.tissue, config.human.tissue_scale, paddle_links)
                   : std::vector<sim::TissueSpring>{};
  limb::LimbParams p;
  p.gravity = config.leg.gravity;
  p.gravity_form = form;
  if (auto model = limb::make_leg_passive(passive, passive_scale)) {
    // The two-link leg has no ankle: it is assumed where its passive moment vanishes.
    const double ankle = limb::passive_rest_ankle(*model);
    p.passive = std::make_shared<limb::PlanarLegPassive>(std::move(model), ankle, form);
  }
  for (auto link : config.leg.links) {
    link.mass *= mass_scale;
    link.length *= length_scale;
    p.links.push_back(link);
  }
  for (const auto& paddle : config.paddles) {
    limb::ContactParams c;
    c.link = link_index(config.leg.links, paddle.link);
    // The controller measures contact positions, so the paddle sits at the
    // same distance along its link in the model whatever the length scale,
    // clamped to the model link's length.
    c.distance = std::min(paddle.distance, p.links[c.link].contact_reach());
    // A model that knows the tissue: the paddle in series with it (isotropic,
    // docs/tissue-and-sensing.md).
    const std::size_t index = p.contacts.size();
    c.stiffness = limb::Mat2::Identity() *
                  (index < tissue.size() ? series_stiffness(paddle.stiffness, tissue[index].stiffness) : paddle.stiffness);
    c.radius = paddle.radius;
    p.contacts.push_back(c);
  }
  limb::validate(p);
  return p;
}

}  // namespace

mpc::ControllerOptions ControllerConfig::options_of(const std::string& name) const {
  const auto it = options.find(name);
  return mpc::resolve_options(name, it == options.end() ? mpc::ControllerOptions{} : it->second);
}

double largest_joint_move(const ProtocolConfig& p) {
  double largest = 0.0;
  for (std::size_t k = 0; k < p.goal.size() && k < p.start.size(); ++k)
    largest = std::max(largest, std::abs(p.goal[k] - p.start[k]));
  return largest;
}

double allowed_time(const ProtocolConfig& p) { return largest_joint_move(p) / p.speed; }

bool is_limb_file(const std::string& limb) {
  return limb.size() > 5 && limb.compare(limb.size() - 5, 5, ".yaml") == 0;
}

std::string scene_path(const Config& config) {
  return config.scene.model.empty() ? sim::default_scene_path(limb_description(config)) : config.scene.model;
}

const sim::LimbDescription& limb_description(const Config& config) {
  const sim::LimbDescription* d = sim::find_limb(config.limb);
  if (d == nullptr) throw std::invalid_argument("limb '" + config.limb + "' is not one of " + sim::limb_names());
  return *d;
}

mpc::MpcParams limb_mpc_params(const sim::LimbDescription& limb) {
  mpc::MpcParams params;
  params.limits.joint = limb.joint_limits();
  return params;
}

LimbDefaults limb_defaults(const std::string& limb) {
  // All of them the limb file's (models/<limb>.limb.yaml).
  const sim::LimbDescription* d = sim::find_limb(limb);
  if (d == nullptr) throw std::invalid_argument("limb '" + limb + "' is not one of " + sim::limb_names());
  LimbDefaults out;
  for (const auto& p : d->paddles)
    out.paddles.push_back({p.link, p.distance, p.stiffness, p.damping, p.radius, p.label, p.pitch_stiffness});
  out.start = d->start;
  out.goal = d->goal;
  out.joint_limits = d->joint_limits();
  return out;
}

YAML::Node without_positions(const YAML::Node& n) {
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : n) out.push_back(without_positions(item));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    // Inserted as they come, so that the reader sees and rejects duplicate
    // keys and keys that are not words, as it does in a file.
    for (const auto& kv : n) out.force_insert(without_positions(kv.first), without_positions(kv.second));
    return out;
  }
  return YAML::Node();
}

namespace {

// The n of "[n]" in an override's key: decimal digits only, as an int.
int list_index(const std::string& origin, const std::string& text) {
  int index = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (text.empty() || text[0] == '-' || ec != std::errc() || end != text.data() + text.size())
    throw yaml::ConfigError(origin + ": [" + text + "] is not a list index");
  return index;
}

// Lookups through a const node: yaml-cpp's non-const operator[] adds the key
// it looks for, which here would grow the shared defaults with every key
// ever set. An absent child is an undefined (but valid) node.
YAML::Node lookup(const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node child = n[key];
  return child.IsDefined() ? child : YAML::Node(YAML::NodeType::Undefined);
}
YAML::Node lookup(const YAML::Node& n, int index) {
  if (!n.IsSequence() || index >= static_cast<int>(n.size())) return YAML::Node(YAML::NodeType::Undefined);
  return n[index];
}

}  // namespace

void set_override(YAML::Node& root, const std::string& path, const YAML::Node& value, const std::string& origin) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // Walk "a.b[2].c", creating maps on the way; a list must exist already.
  std::size_t at = 0;
  std::vector<std::pair<std::string, int>> parts;  // key, or index (>= 0)
  while (at < path.size()) {
    const auto next = path.find_first_of(".[", at);
    const std::string key = path.substr(at, next == std::string::npos ? std::string::npos : next - at);
    if (!key.empty()) parts.push_back({key, -1});
    if (next == std::string::npos) break;
    if (path[next] == '[') {
      const auto close = path.find(']', next);
      if (close == std::string::npos) throw yaml::ConfigError(origin + ": unclosed [");
      parts.push_back({"", list_index(origin, path.substr(next + 1, close - next - 1))});
      at = close + 1;
      if (at < path.size() && path[at] == '.') ++at;
    } else {
      at = next + 1;
    }
  }
  if (parts.empty()) throw yaml::ConfigError(origin + ": empty key");
  // A list the file does not spell out is taken from the built-in defaults
  // of the config's limb, so that paddles[1].stiffness=500 works on an
  // empty config (and names the arm's forearm on `limb: right_arm`).
  static const std::map<std::string, YAML::Node> defaults = [] {
    std::map<std::string, YAML::Node> by_limb;
    for (const sim::LimbDescription* d : sim::all_limbs()) by_limb[d->name] = YAML::Load(dump_config(default_config(d->name)));
    return by_limb;
  }();
  const std::string limb = limb_name(root);
  YAML::Node fallback;
  if (defaults.count(limb) > 0) fallback = defaults.at(limb);
  else if (is_limb_file(limb) && sim::find_limb(limb) != nullptr) fallback = YAML::Load(dump_config(default_config(limb)));
  else fallback = defaults.at(sim::right_leg().name);
  YAML::Node node = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const auto& [key, index] = parts[i];
    if (index < 0 && !last && parts[i + 1].second >= 0 && node.IsMap() && !lookup(node, key).IsDefined() &&
        lookup(fallback, key).IsDefined())
      node[key] = without_positions(lookup(fallback, key));
    fallback.reset(index >= 0 ? lookup(fallback, index) : lookup(fallback, key));
    if (index >= 0) {
      if (!node.IsSequence() || index >= static_cast<int>(node.size()))
        throw yaml::ConfigError(origin + ": index [" + std::to_string(index) +
                                "] needs that list in the config file itself");
      if (last) node[index] = value;
      else node.reset(node[index]);
      continue;
    }
    if (!node.IsMap() && !node.IsNull()) throw yaml::ConfigError(origin + ": '" + key + "' is inside a non-mapping");
    if (last) {
      node[key] = value;
    } else {
      const YAML::Node existing = lookup(node, key);
      if (!existing.IsDefined() || existing.IsNull()) node[key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node child = node[key];
      node.reset(child);
    }
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw yaml::ConfigError("--set " + assignment + ": expected key=value");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw yaml::ConfigError("--set " + path + ": the value is not valid YAML: " + e.msg);
  }
  // Rebuild the value through the API: such nodes carry no position, so
  // errors about them say "--set".
  set_override(root, path, without_positions(value), "--set " + path);
}

namespace {

// `resolved` is the file read on its own: its scene.model, made absolute
// against the file's folder, is what the override must say.
void flatten(const YAML::Node& node, const std::string& prefix, const Config& resolved, std::vector<std::string>& out) {
  // A key with no value (a section whose keys are all commented out) says
  // nothing: it must not replace the other config's section.
  if (node.IsNull()) return;
  if (node.IsMap()) {
    for (const auto& kv : node)
      flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(), resolved, out);
    return;
  }
  YAML::Emitter e;
  if (prefix == "scene.model") e << YAML::DoubleQuoted << resolved.scene.model;
  else e << YAML::Flow << node;
  out.push_back(prefix + "=" + e.c_str());
}

}  // namespace

std::string limb_name(const YAML::Node& root) {
  const YAML::Node limb = lookup(root, "limb");
  if (limb.IsDefined() && limb.IsScalar()) return limb.Scalar();
  const YAML::Node name = lookup(limb, "name");
  return name.IsDefined() && name.IsScalar() ? name.Scalar() : "";
}

std::string limb_of_tree(const YAML::Node& root, const std::string& file) {
  std::string limb = limb_name(root);
  if (limb.empty()) return sim::right_leg().name;
  if (is_limb_file(limb) && !std::filesystem::path(limb).is_absolute())
    limb = (std::filesystem::path(file).parent_path() / limb).lexically_normal().string();
  return limb;
}

std::string limb_of(const std::string& path, const std::vector<std::string>& overrides) {
  std::string limb;
  if (!path.empty()) {
    const YAML::Node root = yaml::load_file(path);
    limb = limb_name(root);
    // A limb file is named relative to its config.
    if (is_limb_file(limb) && !std::filesystem::path(limb).is_absolute())
      limb = (std::filesystem::path(path).parent_path() / limb).lexically_normal().string();
  }
  for (const std::string& o : overrides)
    if (o.rfind("limb=", 0) == 0) limb = o.substr(5);
  return limb;
}

std::vector<std::string> overrides_from_file(const std::string& path, const std::string& base_limb) {
  YAML::Node root = yaml::load_file(path);
  if (root.IsMap() && root["sweep"])
    throw yaml::ConfigError(yaml::location(root["sweep"], path) + ": sweep: a file laid over a config (--with) cannot "
                            "have a sweep section");
  // Its own errors, with its name and lines; it may set a start without a
  // goal, which the config it is laid over then gives.
  // Read as the base's limb (laid over it, the file says the same).
  if (!base_limb.empty() && root.IsMap() && limb_name(root).empty()) root["limb"] = base_limb;
  const Config resolved = read_config(root, path, /*check_movement=*/false);
  std::vector<std::string> out;
  if (root.IsMap()) flatten(root, "", resolved, out);
  return out;
}

void apply_overrides(YAML::Node& root, const std::vector<std::string>& assignments) {
  const auto sets_limb = [](const std::string& a) { return a.rfind("limb=", 0) == 0; };
  for (const auto& a : assignments)
    if (sets_limb(a)) apply_override(root, a);
  for (const auto& a : assignments)
    if (!sets_limb(a)) apply_override(root, a);
}

Config default_config(const std::string& limb) {
  YAML::Node root(YAML::NodeType::Map);
  root["limb"] = limb;
  return read_config(root, "<defaults>", /*check_movement=*/false);
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides, bool check_movement) {
  YAML::Node root = yaml::load_file(path);
  apply_overrides(root, overrides);
  return read_config(root, path, check_movement);
}

Config parse_config(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  YAML::Node root = yaml::load_string(text, name);
  apply_overrides(root, overrides);
  return read_config(root, name);
}

std::vector<std::string> paddle_names(const Config& config) {
  std::vector<std::string> links, labels;
  for (const auto& p : config.paddles) links.push_back(p.link), labels.push_back(p.label);
  return sim::paddle_labels(links, labels);
}

limb::LimbParams world_limb(const Config& config) {
  return limb_from(config, 1.0, 1.0, limb::GravityForm::energy_gradient, config.human.passive_moments,
                   config.human.passive_scale, /*knows_tissue=*/true);
}

limb::LimbParams controller_limb(const Config& config) {
  return limb_from(config, config.model.mass_scale, config.model.length_scale, config.model.gravity_form,
                   config.model.passive_moments, config.model.passive_scale, config.model.tissue);
}

std::vector<std::string> layered_overrides(const std::string& path, const std::vector<std::string>& with,
                                           const std::vector<std::string>& set) {
  std::vector<std::string> all;
  const std::string base_limb = limb_of(path, set);
  for (const std::string& file : with) {
    const std::vector<std::string> o = overrides_from_file(file, base_limb);
    all.insert(all.end(), o.begin(), o.end());
  }
  all.insert(all.end(), set.begin(), set.end());
  return all;
}

Config load_layered_config(const std::string& path, const std::vector<std::string>& with,
                           const std::vector<std::string>& set) {
  const std::vector<std::string> overrides = layered_overrides(path, with, set);
  return path.empty() ? parse_config("", "<defaults>", overrides) : load_config(path, overrides);
}

}  // namespace limbmpc::experiment
