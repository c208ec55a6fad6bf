// The limbmpc configuration: every setting a run depends on, with the paper's
// values as defaults. Each key is described once in experiment/config/config_schema.cpp
// (configs/README.md holds its table).
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "experiment/config/human.hpp"
#include "limb/leg_passive.hpp"
#include "limb/limb_params.hpp"
#include "mpc/controller.hpp"
#include "mpc/limb_controller.hpp"
#include "mpc/trajectory.hpp"
#include "sim/limb_description.hpp"
#include "sim/sensing_stage.hpp"

namespace limbmpc::experiment {

// The leg the controller's model is built from: by default the simulated
// human's nominal leg (nominal_links(human, limb)); leg.links in a config replaces it.
struct LegConfig {
  double gravity = 9.81;
  std::vector<limb::LinkParams> links = nominal_links(HumanConfig{}, sim::right_leg());  // the limb file's
  // Whether the config gave `links` (else they are the person's nominal leg).
  // Not part of a trial's identity: a resolved sweep config leaves derived
  // links out, so that options that change the person change the leg too.
  bool links_given = false;
};

// One impedance-controlled paddle and the contact it makes with the leg.
struct PaddleConfig {
  std::string link;          // name of the leg link it supports
  double distance = 0.0;     // m from that link's proximal joint
  double stiffness = 1000.0; // N/m, K = k I (Eq. 3, Eq. 23)
  double damping = 600.0;    // N s/m, D = d I (Eq. 23)
  // m below the link axis in the controller's model; NaN: the link's radius.
  double radius = std::numeric_limits<double>::quiet_NaN();
  std::string label{};       // its name in columns and messages; "": from its link
  // N m/rad: a wrist turning the paddle with its link (sim/impedance.hpp); 0: a free hinge (the paper's).
  double pitch_stiffness = 0.0;
};

// The controller's own model of the leg: the simulated leg scaled, so that
// model error is a parameter (paper Sec. V-B).
struct ModelConfig {
  limb::GravityForm gravity_form = limb::GravityForm::paper_eq20;
  double mass_scale = 1.0;
  double length_scale = 1.0;
  // h(q) of the controller's model; unless the config says otherwise, those
  // of the simulated human (resolved when the config is read).
  limb::PassiveModelKind passive_moments = limb::PassiveModelKind::none;
  double passive_scale = 1.0;
  // Whether the config gave them (else they follow human.*); see LegConfig.
  bool passive_moments_given = false;
  bool passive_scale_given = false;
  // Whether the model knows the person's tissue: each contact's K is then
  // the paddle's stiffness in series with the tissue's (human.tissue).
  bool tissue = false;
};

// The MuJoCo scene and what the experiment sets in it from code.
struct SceneConfig {
  std::string model;             // MJCF file; empty: the built-in models/supine_human.xml
  double timestep = 0.001;       // s (1 kHz)
  double paddle_hinge_damping = 20.0;  // N m s/rad (Eq. 24)
  int noslip_iterations = -1;          // MuJoCo's noslip passes; -1: as the scene file says
};

// MpcParams{} with the joint limits of `limb` (its limb file's links[].limits).
mpc::MpcParams limb_mpc_params(const sim::LimbDescription& limb);

// The MPC (Fig. 2 and Sec. IV-A): weights, limits, rate and QP backend,
// shared by the controllers built on its QP; and each controller's own options.
struct ControllerConfig {
  std::string type = "paper_mpc";  // a name in the controller registry (mpc/limb_controller.hpp)
  double rate_hz = 3.0;
  // The leg's joint limits; read_config sets the config's limb's.
  mpc::MpcParams mpc = limb_mpc_params(sim::right_leg());
  // This many soft-mode steps in a row end the trial ("hard-infeasible QP streak").
  int infeasible_streak = 45;
  // The controller that brings a leg that settled away from the start pose
  // there, with the true leg's model (the authors used their MPC).
  std::string settle = "paper_mpc";
  // Options by controller name, from the section named after it
  // (controller.velocity_mpc.velocity_gain). A config that was read holds
  // those of `type` and `settle`, every declared option filled in; only
  // theirs enter a trial's identity (dump_config).
  std::map<std::string, mpc::ControllerOptions> options;
  // The options of `name`, defaults for those not held.
  mpc::ControllerOptions options_of(const std::string& name) const;
};

// The trial protocol (Sec. IV-B, IV-D, and the authors' main loop).
struct ProtocolConfig {
  // rad, each link from horizontal; the paper's leg's start and Goal 1 (its
  // limb file's, as every limb's are: read_config sets the config's limb's).
  std::vector<double> start = sim::right_leg().start;
  std::vector<double> goal = sim::right_leg().goal;
  mpc::TrajectoryParams trajectory;
  double hold_time = 5.0;      // s within q_thresh_goal that ends a movement
  double settle_time = 2.0;    // s of passive hold after the paddles are placed
  double speed = 0.017;        // rad/s: T = max|dq| / speed (Sec. IV-E)
  double cap_factor = 3.0;     // a phase not finished after cap_factor x its allowed time ends the trial
  // The path between start and goal: the paper's straight joint-space line,
  // or one planned around the platform (experiment/protocol/path_planner.hpp).
  std::string path = "straight";
  double clearance_margin = 0.01;  // m a planned path keeps from the platform
  bool skip_unreachable = false;   // do not run a trial whose goal the leg cannot reach
};

// T = max|goal - start| / speed: the time a movement is allowed (Sec. IV-E).
double allowed_time(const ProtocolConfig& protocol);
// max over joints of |goal - start|, rad.
double largest_joint_move(const ProtocolConfig& protocol);
// Whether a config's `limb` names a limb file (….yaml) rather than a built-in limb.
bool is_limb_file(const std::string& limb);

// Success criteria (Sec. IV-E).
struct MetricsConfig {
  double max_slip = 0.015;     // m
  double lost_contact_time = 1.0;  // s without contact on a paddle that ends the trial
};

// What the controller is given: perfect by default (the paper), or with
// noise, bias, latency and a force filter (sim/sensing_stage.hpp).
using SensingConfig = sim::SensingParams;

// What a trial writes besides steps.csv and summary.json.
struct OutputConfig {
  // Rows per second of trace.csv, the physics-rate record of the trial (one
  // row every round(physics rate / trace_hz) steps); 0: no trace. At most
  // the physics rate.
  double trace_hz = 0.0;
};

// What a limb's config starts from when the file does not say: its paddles
// and its start and goal poses (the leg's are the paper's; the arm's are
// limbmpc's, configs/README.md).
struct LimbDefaults {
  std::vector<PaddleConfig> paddles;
  std::vector<double> start, goal;
  std::vector<std::pair<double, double>> joint_limits;  // the MPC's (Eq. 10), on relative angles
};
LimbDefaults limb_defaults(const std::string& limb);

struct Config {
  // Which limb the robot moves: "right_leg" (the paper) or "right_arm"
  // (sim/limb_description.hpp). It chooses the built-in scene, the
  // controller's nominal links and the defaults of paddles and protocol.
  std::string limb = "right_leg";  // a built-in limb's name, or a limb file's path
  SceneConfig scene;
  HumanConfig human;
  ControllerConfig controller;
  SensingConfig sensing;
  ProtocolConfig protocol;
  MetricsConfig metrics;
  OutputConfig output;
  LegConfig leg;
  std::vector<PaddleConfig> paddles = limb_defaults(sim::right_leg().name).paddles;  // the limb file's
  ModelConfig model;
};

// Reads a config file over the defaults. Throws yaml::ConfigError naming
// file, line and key for any unknown key, wrong type or non-physical value.
// `overrides` are "dotted.key=value" strings (value in YAML syntax, e.g.
// protocol.goal=[0.5,0.1]), applied before validation and reported as
// coming from --set.
// check_movement: refuse a goal within q_thresh_goal of the start (see
// movement_problem); off for a sweep's base and for stored trials.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {},
                   bool check_movement = true);
Config parse_config(const std::string& text, const std::string& name,
                    const std::vector<std::string>& overrides = {});

// Reads a YAML tree (already loaded, overrides applied); `name` labels errors.
Config read_config_node(const YAML::Node& root, const std::string& name, bool check_movement = true);

// Why this protocol moves the leg nowhere (its goal within q_thresh_goal of
// its start, so T = 0), or "" when it is a movement.
std::string movement_problem(const ProtocolConfig& protocol);

// Applies one override to a YAML tree; throws yaml::ConfigError if malformed.
void apply_override(YAML::Node& root, const std::string& assignment);
// Applies them all, any "limb=" first: the limb decides the defaults an
// index into a list (paddles[1].stiffness) starts from, whatever the order.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& assignments);

// Every default of a config for this limb (limb_defaults, and the paper
// ragdoll's nominal links of that limb), as read from an empty file.
Config default_config(const std::string& limb);

// A config file as overrides ("dotted.key=value", one per leaf; lists whole),
// to lay it over another config (--with). The file is validated on its own
// first, so its errors name it; a sweep section is refused.
// A file that does not say `limb` is validated for `base_limb` (the limb of
// the config it is laid over; "" for the default), so an arm-only key
// (controller.limits.elbow) is accepted over an arm config.
std::vector<std::string> overrides_from_file(const std::string& path, const std::string& base_limb = "");

// Every override a command's --with files and --set assignments make, in
// the order they apply: each --with file (validated for the limb `path` and
// `set` name) as overrides, then `set`. The CLI's trial and run and the
// Python module lay configs this way.
std::vector<std::string> layered_overrides(const std::string& path, const std::vector<std::string>& with,
                                           const std::vector<std::string>& set);
// The config `path` names ("": the defaults, named "<defaults>" in errors)
// with `with` and `set` laid over it (layered_overrides).
Config load_layered_config(const std::string& path, const std::vector<std::string>& with,
                           const std::vector<std::string>& set);

// The limb a YAML tree names (`limb: x` or `limb: {name: x}`), "" for none.
std::string limb_name(const YAML::Node& root);
// The limb a config tree read from `file` moves (a limb file made relative
// to it; the paper's leg when it names none).
std::string limb_of_tree(const YAML::Node& root, const std::string& file);
// The limb a config file (or "" for none) and its --set overrides name,
// read without validating anything else; "" when neither says.
std::string limb_of(const std::string& path, const std::vector<std::string>& overrides);

// Sets `value` at a dotted path such as "paddles[1].stiffness", as --set
// does; the value keeps the positions it has (a sweep's variations keep
// their file positions). Errors in the path start with `origin`.
void set_override(YAML::Node& root, const std::string& path, const YAML::Node& value, const std::string& origin);

// The scene file to load (the limb's built-in one when scene.model is empty).
std::string scene_path(const Config& config);

// The limb's description (sim::find_limb(config.limb), never null for a
// config that was read).
const sim::LimbDescription& limb_description(const Config& config);


// The paddles' labels for records and messages (sim::paddle_labels of the
// links the config puts them on).
std::vector<std::string> paddle_names(const Config& config);

// The leg as it really is (world) and as the controller believes it is.
limb::LimbParams world_limb(const Config& config);
limb::LimbParams controller_limb(const Config& config);

}  // namespace limbmpc::experiment
