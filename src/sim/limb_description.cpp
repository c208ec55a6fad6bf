#include "sim/limb_description.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "common/yaml_reader.hpp"
#include "sim/limb_fields.hpp"
#include "sim/mujoco_errors.hpp"
#include "sim/scene.hpp"

namespace limbmpc::sim {
namespace {

namespace fs = std::filesystem;
using yaml::Range;
using yaml::Reader;

// Where each named thing was written, so that the scene check can point at it.
struct Positions {
  std::vector<Reader> links, paddles;
};

void read_link(Reader r, LinkDescription& link) {
  r.read("name", link.name);
  r.read("body", link.body);
  r.read("joint", link.joint);
  r.read("joint_name", link.joint_name);
  std::vector<double> limits;
  r.read("limits", limits, 2, Range{-10.0, 10.0});
  r.read("scene_length", link.scene_length, Range::positive());
  Reader n = r.map("nominal");
  // The link's name is its own key, not the nominal block's.
  static const std::vector<schema::Field<limb::LinkParams>> fields = link_fields();
  schema::read_fields(n, fields, link.nominal, {"name"});
  n.done();
  r.done();
  for (const char* key : {"name", "body", "joint", "joint_name"})
    if (!r.has(key)) r.fail(key, "is required");
  if (limits.size() != 2) r.fail("limits", "is required: [min, max] of the joint's angle, rad");
  if (limits[0] > limits[1]) r.fail("limits", "minimum exceeds maximum");
  link.limits = {limits[0], limits[1]};
  for (const char* key : {"length", "mass"})
    if (!n.has(key)) n.fail(key, "is required (the controller's nominal link for this scene)");
  link.nominal.name = link.name;
}

void read_paddle(Reader r, const LimbDescription& limb, PaddleDescription& p) {
  r.read("body", p.body);
  static const std::vector<schema::Field<PaddleDescription>> fields = paddle_fields<PaddleDescription>();
  schema::read_fields(r, fields, p);
  r.done();
  for (const char* key : {"body", "link", "distance"})
    if (!r.has(key)) r.fail(key, "is required");
  const int k = limb.link_index(p.link);
  if (k < 0) r.fail("link", "names no link of this limb ('" + p.link + "'; it has " + limb.link_list() + ")");
  if (p.distance > limb.links[k].nominal.contact_reach())
    r.fail("distance", "lies beyond the end of link '" + p.link + "'");
  if (r.has("label") && !valid_paddle_label(p.label))
    r.fail("label", "'" + p.label + "' is not a label (a lower-case letter, then letters, digits or '_')");
}

// Every name the limb gives exists in its scene, of the right kind, nested
// as a chain. Errors point at the limb file's key.
void check_against_scene(const LimbDescription& limb, const Reader& top, const Positions& at) {
  std::string error;
  const ModelPtr model = load_mjcf(limb.scene, error);
  if (!model) top.fail("scene", "MuJoCo could not load '" + limb.scene + "': " + error);
  const mjModel* m = model.get();
  const std::string scene = fs::path(limb.scene).filename().string();
  auto id = [&](const Reader& r, const std::string& key, mjtObj type, const std::string& name) {
    const int found = mj_name2id(m, type, name.c_str());
    if (found < 0) r.fail(key, "the scene " + scene + " has no " + mju_type2Str(type) + " named '" + name + "'");
    return found;
  };
  id(top, "base", mjOBJ_BODY, limb.base_body);
  const int root = id(top, "root_joint", mjOBJ_JOINT, limb.root_joint);
  if (m->jnt_type[root] != mjJNT_FREE) top.fail("root_joint", "'" + limb.root_joint + "' is not a free joint");
  int parent = id(top, "base", mjOBJ_BODY, limb.base_body);
  for (int k = 0; k < limb.link_count(); ++k) {
    const LinkDescription& l = limb.links[k];
    const Reader& r = at.links[k];
    const int body = id(r, "body", mjOBJ_BODY, l.body);
    const int joint = id(r, "joint", mjOBJ_JOINT, l.joint);
    if (m->jnt_type[joint] != mjJNT_HINGE) r.fail("joint", "'" + l.joint + "' is not a hinge");
    if (m->jnt_bodyid[joint] != body) r.fail("joint", "'" + l.joint + "' does not turn body '" + l.body + "'");
    if (k > 0 && m->body_parentid[body] != parent)
      r.fail("body", "'" + l.body + "' is not a child of the previous link's body '" + limb.links[k - 1].body + "'");
    parent = body;
  }
  if (!limb.distal_body.empty()) {
    const int distal = id(top, "distal", mjOBJ_BODY, limb.distal_body);
    if (m->body_parentid[distal] != parent)
      top.fail("distal", "'" + limb.distal_body + "' is not a child of the last link's body");
    if (!limb.distal_joint.empty()) {
      const int joint = id(top, "distal", mjOBJ_JOINT, limb.distal_joint);
      if (m->jnt_bodyid[joint] != distal) top.fail("distal", "'" + limb.distal_joint + "' does not turn the distal body");
    }
  } else if (limb.links.back().scene_length <= 0.0) {
    at.links.back().fail("scene_length", "is required for a last link without a distal body");
  }
  for (int i = 0; i < limb.paddle_count(); ++i) {
    const PaddleDescription& p = limb.paddles[i];
    const Reader& r = at.paddles[i];
    id(r, "body", mjOBJ_BODY, p.body);
    const int geom = id(r, "body", mjOBJ_GEOM, p.body);
    if (m->geom_type[geom] != mjGEOM_BOX) r.fail("body", "geom '" + p.body + "' is not a box");
    for (const char* suffix : {"_x", "_z", "_pitch"}) id(r, "body", mjOBJ_JOINT, p.body + suffix);
  }
}

std::shared_ptr<const LimbDescription> read_limb_file(const std::string& path) {
  const YAML::Node root = yaml::load_file(path);
  auto limb = std::make_shared<LimbDescription>();
  LimbDescription& d = *limb;
  d.file = path;
  Reader top(root, path);
  Positions at;
  top.read("name", d.name);
  top.read("noun", d.noun);
  std::string scene;
  top.read("scene", scene);
  top.read("base", d.base_body);
  top.read("root_joint", d.root_joint);
  for (const char* key : {"name", "noun", "scene", "base", "root_joint"})
    if (!top.has(key)) top.fail(key, "is required");
  d.scene = (fs::path(path).parent_path() / scene).lexically_normal().string();
  for (Reader item : top.list_of_maps("links")) {
    LinkDescription link;
    read_link(item, link);
    if (d.link_index(link.name) >= 0) item.fail("name", "link name '" + link.name + "' is used twice");
    for (const auto& other : d.links)
      if (other.joint_name == link.joint_name) item.fail("joint_name", "'" + link.joint_name + "' is used twice");
    d.links.push_back(link);
    at.links.push_back(item);
  }
  if (d.links.empty()) top.fail("links", "needs at least one link");
  if (d.link_count() > limb::kMaxJoints)
    top.fail("links", "at most " + std::to_string(limb::kMaxJoints) + " links are supported");
  if (top.has("distal")) {
    Reader distal = top.map("distal");
    distal.read("body", d.distal_body);
    distal.read("joint", d.distal_joint);
    distal.done();
    if (d.distal_body.empty()) distal.fail("body", "is required");
  }
  for (Reader item : top.list_of_maps("paddles")) {
    PaddleDescription p;
    read_paddle(item, d, p);
    for (const auto& other : d.paddles)
      if (other.body == p.body) item.fail("body", "paddle body '" + p.body + "' is used twice");
    d.paddles.push_back(p);
    at.paddles.push_back(item);
  }
  if (d.paddles.empty()) top.fail("paddles", "needs at least one paddle");
  {
    std::vector<std::string> links, labels;
    for (const auto& p : d.paddles) links.push_back(p.link), labels.push_back(p.label);
    const std::vector<std::string> names = paddle_labels(links, labels);
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (names[i] == names[j])
          at.paddles[i].fail(d.paddles[i].label.empty() ? "link" : "label",
                             "two paddles would both be called '" + names[i] + "': give one a label");
  }
  if (d.paddle_count() > limb::kMaxContacts)
    top.fail("paddles", "at most " + std::to_string(limb::kMaxContacts) + " paddles are supported");
  const std::size_t m = d.links.size();
  top.read("start", d.start, static_cast<int>(m), Range{-3.2, 3.2});
  top.read("goal", d.goal, static_cast<int>(m), Range{-3.2, 3.2});
  if (d.start.size() != m) top.fail("start", "is required: one angle per link");
  if (d.goal.size() != m) top.fail("goal", "is required: one angle per link");
  top.read_choice("generated", d.generated, {"", "leg", "arm"});
  top.read("leg_passive", d.leg_passive);
  top.done();
  if (!d.generated.empty() && m != 2)
    top.fail("generated", "a generated " + d.generated + " has two links (de Leva's segments); this limb has " +
                              std::to_string(m));
  if (d.leg_passive && (m != 2 || d.distal_joint.empty()))
    top.fail("leg_passive", "the leg's passive moments are of a two-link leg with its ankle hinged");
  check_against_scene(d, top, at);
  return limb;
}

struct Cache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const LimbDescription>> by_path;
};
Cache& cache() {
  static Cache c;
  return c;
}

struct BuiltIn {
  std::vector<std::shared_ptr<const LimbDescription>> owned;
  std::vector<const LimbDescription*> limbs;
};

const BuiltIn& built_in() {
  static const BuiltIn b = [] {
    BuiltIn out;
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(models_dir(), ec)) {
      const std::string f = entry.path().filename().string();
      if (f.size() > 10 && f.compare(f.size() - 10, 10, ".limb.yaml") == 0) files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) out.owned.push_back(load_limb_file(f));
    for (const auto& l : out.owned) out.limbs.push_back(l.get());
    // The paper's limb first: it is what a config without `limb` means.
    std::stable_partition(out.limbs.begin(), out.limbs.end(),
                          [](const LimbDescription* l) { return l->name == "right_leg"; });
    return out;
  }();
  return b;
}

const LimbDescription& built_in_named(const std::string& name) {
  for (const LimbDescription* d : built_in().limbs)
    if (d->name == name) return *d;
  throw std::runtime_error("the built-in limb '" + name + "' is missing from " + models_dir() +
                           " (" + name + ".limb.yaml)");
}

}  // namespace

int LimbDescription::link_index(const std::string& link_name) const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].name == link_name) return static_cast<int>(k);
  return -1;
}

std::vector<std::string> LimbDescription::link_names() const {
  std::vector<std::string> out;
  for (const auto& l : links) out.push_back(l.name);
  return out;
}

std::vector<std::string> LimbDescription::joint_names() const {
  std::vector<std::string> out;
  for (const auto& l : links) out.push_back(l.joint_name);
  return out;
}

std::string LimbDescription::link_list() const {
  std::string out;
  for (std::size_t k = 0; k < links.size(); ++k)
    out += (k == 0 ? "" : k + 1 == links.size() ? " and " : ", ") + links[k].name;
  return out;
}

std::vector<std::string> paddle_labels(const std::vector<std::string>& paddle_links,
                                       const std::vector<std::string>& labels) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < paddle_links.size(); ++i) {
    if (i < labels.size() && !labels[i].empty()) {
      out.push_back(labels[i]);
      continue;
    }
    const std::string& link = paddle_links[i];
    long before = 0;
    for (std::size_t j = 0; j < i; ++j)
      before += paddle_links[j] == link && (j >= labels.size() || labels[j].empty());
    out.push_back(before == 0 ? link : link + "_" + std::to_string(before + 1));
  }
  return out;
}

bool valid_paddle_label(const std::string& label) {
  if (label.empty() || label.size() > 32) return false;
  for (const char c : label)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return label[0] >= 'a' && label[0] <= 'z';
}

std::shared_ptr<const LimbDescription> load_limb_file(const std::string& path) {
  Cache& c = cache();
  std::error_code ec;
  const std::string key = fs::weakly_canonical(path, ec).string();
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    if (auto it = c.by_path.find(key); it != c.by_path.end()) return it->second;
  }
  auto limb = read_limb_file(path);
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.by_path.emplace(key, limb).first->second;
}

const LimbDescription& right_leg() {
  static const LimbDescription& d = built_in_named("right_leg");
  return d;
}

const LimbDescription& right_arm() {
  static const LimbDescription& d = built_in_named("right_arm");
  return d;
}

const std::vector<const LimbDescription*>& all_limbs() { return built_in().limbs; }

const LimbDescription* find_limb(const std::string& name_or_path) {
  const std::string& n = name_or_path;
  if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) return load_limb_file(n).get();
  for (const LimbDescription* d : all_limbs())
    if (d->name == n) return d;
  return nullptr;
}

std::string limb_names() {
  std::string out;
  for (const LimbDescription* d : all_limbs()) out += (out.empty() ? "" : ", ") + d->name;
  return out;
}

}  // namespace limbmpc::sim
