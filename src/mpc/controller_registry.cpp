#include <map>
#include <mutex>
#include <stdexcept>

#include "mpc/adaptive_mpc.hpp"
#include "mpc/horizon_mpc.hpp"
#include "mpc/kinematic_controller.hpp"
#include "mpc/limb_controller.hpp"
#include "mpc/paper_mpc.hpp"
#include "mpc/velocity_mpc.hpp"

namespace limbmpc::mpc {
namespace {

struct Entry {
  std::string description;
  ControllerFactory factory;
  std::vector<schema::Key> options = {};  // none for most
};

// The paper's MPC with one thing taken away, as a reviewer would ask.
ControllerFactory ablation(void (*change)(MpcParams&)) {
  return [change](const ControllerContext& context) {
    ControllerContext changed = context;
    change(changed.mpc);
    return make_paper_mpc(changed);
  };
}

std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> entries = {
      // One line per built-in controller.
      {"paper_mpc", {"the paper's one-step MPC (Fig. 2): costs 7-9, constraints 10-13", make_paper_mpc}},
      {"paper_mpc_no_force_cost",
       {"the paper's MPC without its force costs (beta = gamma = 0)",
        ablation([](MpcParams& p) { p.weights.beta = p.weights.gamma = 0.0; })}},
      {"paper_mpc_no_friction_cone",
       {"the paper's MPC without the friction-cone rows (Eq. 12)", ablation([](MpcParams& p) { p.rows.friction_cone = false; })}},
      {"paper_mpc_no_normal_band",
       {"the paper's MPC without the normal-force band (Eq. 13)", ablation([](MpcParams& p) { p.rows.normal_band = false; })}},
      {"paper_mpc_no_step_limit",
       {"the paper's MPC without the step limit (Eq. 11)", ablation([](MpcParams& p) { p.rows.step_limit = false; })}},
      {"kinematic",
       {"no MPC: each paddle follows its contact point's desired motion J dq_des, plus the change of the "
        "static holding offset, within the step limit",
        make_kinematic_controller}},
      {"velocity_mpc",
       {"the paper's MPC aiming at the pose extrapolated from the leg's measured motion",
        make_velocity_mpc, velocity_mpc_options()}},
      {"tracking_mpc",
       {"velocity_mpc damping only the leg's motion relative to its moving target", make_tracking_mpc,
        velocity_mpc_options()}},
      {"horizon_mpc",
       {"the paper's MPC planning N steps ahead over the waypoints ahead (condensed QP, Fig. 2's rows at every "
        "stage), applying the first",
        make_horizon_mpc, horizon_mpc_options()}},
      {"adaptive_mpc",
       {"horizon_mpc (one step by default) whose model's mass, length, passive-moment and stiffness scales are "
        "estimated online (RLS, excitation-gated forgetting)",
        make_adaptive_mpc, adaptive_mpc_options()}},
  };
  return entries;
}

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void register_controller(const std::string& name, const std::string& description, ControllerFactory factory,
                         std::vector<schema::Key> options) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[name] = Entry{description, std::move(factory), std::move(options)};
}

bool has_controller(const std::string& name) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  return registry().count(name) > 0;
}

std::vector<std::string> controller_names() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> names;
  for (const auto& [name, entry] : registry()) names.push_back(name);
  return names;
}

std::string controller_description(const std::string& name) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  const auto it = registry().find(name);
  return it == registry().end() ? "" : it->second.description;
}

std::vector<schema::Key> controller_options(const std::string& name) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  const auto it = registry().find(name);
  return it == registry().end() ? std::vector<schema::Key>{} : it->second.options;
}

ControllerOptions resolve_options(const std::string& name, const ControllerOptions& given) {
  const std::vector<schema::Key> keys = controller_options(name);
  ControllerOptions out(keys);
  for (const auto& [option, value] : given.all()) {
    if (!out.has(option)) throw std::invalid_argument("controller " + name + " has no option '" + option + "'");
    if (out.at(option).index() != value.index())
      throw std::invalid_argument("controller " + name + "'s option '" + option + "' has another type");
    out.set(option, value);
  }
  return out;
}

std::unique_ptr<LimbController> make_controller(const std::string& name, const ControllerContext& context) {
  ControllerFactory factory;
  {
    const std::lock_guard<std::mutex> lock(registry_mutex());
    const auto it = registry().find(name);
    if (it == registry().end()) {
      std::string known;
      for (const auto& [n, entry] : registry()) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("no controller named '" + name + "' (known: " + known + ")");
    }
    factory = it->second.factory;
  }
  ControllerContext resolved = context;
  resolved.options = resolve_options(name, context.options);
  return factory(resolved);
}

}  // namespace limbmpc::mpc
