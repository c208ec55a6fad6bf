#include "experiment/sweep/manifest.hpp"

#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/json.hpp"
#include "common/version.hpp"

namespace limbmpc::experiment {

TrialIdentity identity_of(const TrialSpec& t, const Sweep& sweep) {
  TrialIdentity m;
  m.index = t.index;
  m.id = t.id;
  m.group = t.group;
  m.goal = t.goal;
  for (std::size_t k = 0; k < sweep.set_names.size(); ++k) m.variations.push_back({sweep.set_names[k], t.labels[k]});
  m.config_hash = t.hash;
  return m;
}

Manifest manifest_of(const Sweep& sweep) {
  Manifest m;
  m.sweep_hash = sweep.hash;
  m.set_names = sweep.set_names;
  m.link_names = sweep.link_names;
  for (const TrialSpec& t : sweep.trials) m.trials.push_back(identity_of(t, sweep));
  return m;
}

void write_manifest(const std::filesystem::path& run_dir, const Manifest& manifest) {
  Json j;
  j["format"] = "limbmpc-manifest-1";
  j["limbmpc_version"] = kVersion;
  j["sweep_hash"] = manifest.sweep_hash;
  j["variation_sets"] = manifest.set_names;
  if (manifest.link_names != Manifest{}.link_names) j["link_names"] = manifest.link_names;
  Json trials = Json::array();
  for (const TrialIdentity& t : manifest.trials) {
    Json e;
    e["index"] = t.index;
    e["id"] = t.id;
    e["group"] = t.group;
    Json goal = Json::array();
    for (const double g : t.goal) goal.push_back(json_number(g));
    e["goal"] = goal;
    Json v = Json::object();
    for (const auto& [set, option] : t.variations) v[set] = option;
    e["variations"] = v;
    e["config_hash"] = t.config_hash;
    trials.push_back(std::move(e));
  }
  j["trials"] = std::move(trials);
  write_file_atomically(run_dir / "manifest.json", json_text(j));
}

Manifest read_manifest(const std::filesystem::path& run_dir) {
  const std::filesystem::path path = run_dir / "manifest.json";
  if (!std::filesystem::exists(path))
    throw std::runtime_error(run_dir.string() + ": no manifest.json: not a run folder of limbmpc " + kVersion +
                             " (a folder from an older version must be run again)");
  const Json j = read_json_file(path);
  try {
    if (j.value("format", "") != "limbmpc-manifest-1") throw std::runtime_error("unknown format");
    Manifest m;
    m.sweep_hash = j.at("sweep_hash").get<std::string>();
    m.set_names = j.at("variation_sets").get<std::vector<std::string>>();
    if (j.contains("link_names")) {
      const auto names = j.at("link_names").get<std::vector<std::string>>();
      if (names.empty()) throw std::runtime_error("link_names is empty");
      m.link_names = names;
    }
    for (const Json& e : j.at("trials")) {
      TrialIdentity t;
      t.index = e.at("index").get<int>();
      t.id = e.at("id").get<std::string>();
      t.group = e.at("group").get<std::string>();
      t.goal.clear();
      for (const Json& g : e.at("goal")) t.goal.push_back(json_to_double(g, "goal"));
      if (t.goal.size() != m.link_names.size()) throw std::runtime_error("a goal has not one angle per link");
      for (const auto& [set, option] : e.at("variations").items()) t.variations.push_back({set, option.get<std::string>()});
      t.config_hash = e.at("config_hash").get<std::string>();
      if (t.index != static_cast<int>(m.trials.size())) throw std::runtime_error("trial indices out of order");
      m.trials.push_back(std::move(t));
    }
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": malformed manifest: " + e.what());
  }
}

}  // namespace limbmpc::experiment
