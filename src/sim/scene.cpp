#include "sim/scene.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "sim/mujoco_errors.hpp"

#ifndef LIMBMPC_MODELS_DIR
#define LIMBMPC_MODELS_DIR "models"
#endif

namespace limbmpc::sim {
namespace {

int require_id(const mjModel* m, mjtObj type, const std::string& name, const std::string& path) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw std::runtime_error(path + ": the scene has no " + mju_type2Str(type) + " named '" + name + "'");
  return id;
}

}  // namespace

std::string models_dir() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("LIMBMPC_MODELS")) return dir;
  // An installed binary (bin/limbmpc) finds share/limbmpc/models beside it;
  // a binary in the build tree falls back to the source tree's models/.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "limbmpc" / "models";
    if (fs::exists(installed / "supine_human.xml", ec)) return installed.string();
  }
  return LIMBMPC_MODELS_DIR;
}

std::string default_scene_path() { return (std::filesystem::path(models_dir()) / "supine_human.xml").string(); }

std::string default_scene_path(const LimbDescription& limb) { return limb.scene; }

namespace {

struct LoadCall {
  const char* path;
  char* error;
  int error_size;
  mjModel* model = nullptr;
};
void load_call(void* p) {
  auto* c = static_cast<LoadCall*>(p);
  c->model = mj_loadXML(c->path, nullptr, c->error, c->error_size);
}

// MJCF text through MuJoCo's virtual file system, inside a guarded call.
// The VFS is made outside it: a MuJoCo error longjmps out of the call.
struct TextLoadCall {
  const mjVFS* vfs;
  const char* file;
  char* error;
  int error_size;
  mjModel* model = nullptr;
};
void text_load_call(void* p) {
  auto* c = static_cast<TextLoadCall*>(p);
  c->model = mj_loadXML(c->file, c->vfs, c->error, c->error_size);
}

}  // namespace

ModelPtr load_mjcf(const std::string& path, std::string& error) {
  char text[1024] = "";
  LoadCall call{path.c_str(), text, sizeof text};
  guarded_call(load_call, &call);
  error = text;
  return ModelPtr(call.model);
}

Scene Scene::load(const std::string& path, const LimbDescription& limb) {
  std::string error;
  ModelPtr model = load_mjcf(path, error);
  if (!model) throw std::runtime_error(path + ": MuJoCo could not load the scene: " + error);
  return from_model(model.release(), path, limb);
}

Scene Scene::from_text(const std::string& xml, const std::string& name, const LimbDescription& limb) {
  char error[1024] = "";
  // mjVFS holds fixed tables of file names (megabytes): not on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error(name + ": could not make MuJoCo's in-memory file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  TextLoadCall call{vfs.get(), file, error, sizeof error};
  try {
    guarded_call(text_load_call, &call);
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  if (call.model == nullptr) throw std::runtime_error(name + ": MuJoCo could not load the scene: " + error);
  return from_model(call.model, name, limb);
}

Scene Scene::from_model(mjModel* raw, const std::string& path, const LimbDescription& limb) {
  Scene s;
  s.model_.reset(raw);
  s.path_ = path;
  const mjModel* m = raw;
  SceneIds& ids = s.ids_;
  ids.limb = &limb;
  ids.base = require_id(m, mjOBJ_BODY, limb.base_body, path);
  ids.root_qpos = m->jnt_qposadr[require_id(m, mjOBJ_JOINT, limb.root_joint, path)];
  const int n_links = limb.link_count();
  for (int k = 0; k < n_links; ++k) {
    const LinkDescription& l = limb.links[k];
    ids.links.push_back(require_id(m, mjOBJ_BODY, l.body, path));
    ids.joints.push_back(require_id(m, mjOBJ_JOINT, l.joint, path));
    ids.joint_qpos.push_back(m->jnt_qposadr[ids.joints[k]]);
    if (m->jnt_type[ids.joints[k]] != mjJNT_HINGE)
      throw std::runtime_error(path + ": joint '" + l.joint + "' of the " + limb.name + " is not a hinge");
    if (k > 0 && m->body_parentid[ids.links[k]] != ids.links[k - 1])
      throw std::runtime_error(path + ": the " + limb.name + "'s body '" + l.body + "' is not a child of '" +
                               limb.links[k - 1].body + "'");
  }
  if (!limb.distal_body.empty()) {
    ids.distal = require_id(m, mjOBJ_BODY, limb.distal_body, path);
    if (m->body_parentid[ids.distal] != ids.links.back())
      throw std::runtime_error(path + ": the " + limb.name + "'s distal body '" + limb.distal_body +
                               "' is not a child of '" + limb.links.back().body + "'");
  }
  if (!limb.distal_joint.empty()) {
    ids.distal_joint = require_id(m, mjOBJ_JOINT, limb.distal_joint, path);
    ids.distal_qpos = m->jnt_qposadr[ids.distal_joint];
  }
  for (const PaddleDescription& pd : limb.paddles) {
    PaddleIds p;
    const std::string& n = pd.body;
    p.body = require_id(m, mjOBJ_BODY, n, path);
    p.geom = require_id(m, mjOBJ_GEOM, n, path);
    p.joint_x = require_id(m, mjOBJ_JOINT, n + "_x", path);
    p.joint_z = require_id(m, mjOBJ_JOINT, n + "_z", path);
    p.joint_pitch = require_id(m, mjOBJ_JOINT, n + "_pitch", path);
    p.qpos_x = m->jnt_qposadr[p.joint_x];
    p.qpos_z = m->jnt_qposadr[p.joint_z];
    p.qpos_pitch = m->jnt_qposadr[p.joint_pitch];
    p.dof_x = m->jnt_dofadr[p.joint_x];
    p.dof_z = m->jnt_dofadr[p.joint_z];
    p.dof_pitch = m->jnt_dofadr[p.joint_pitch];
    p.tissue_joint = mj_name2id(m, mjOBJ_JOINT, (n + "_tissue").c_str());
    if (p.tissue_joint >= 0) p.qpos_tissue = m->jnt_qposadr[p.tissue_joint];
    p.mass = m->body_subtreemass[p.body];
    p.half_thickness = m->geom_size[3 * p.geom + 2];
    for (int k = 0; k < 3; ++k) p.origin[k] = m->body_pos[3 * p.body + k];
    ids.paddles.push_back(p);
  }
  ids.is_limb_geom.assign(m->ngeom, 0);
  ids.is_platform_geom.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const bool on_limb =
        body == ids.distal || std::find(ids.links.begin(), ids.links.end(), body) != ids.links.end();
    if (on_limb) ids.limb_visual_geoms.push_back(g);
    // Visual-only geoms (contype = conaffinity = 0) never appear in a contact.
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    const bool platform = name != nullptr && std::string(name).rfind("platform", 0) == 0;
    if (on_limb) {
      ids.limb_geoms.push_back(g);
      ids.is_limb_geom[g] = 1;
    } else if (platform) {
      ids.platform_geoms.push_back(g);
      ids.is_platform_geom[g] = 1;
    }
  }
  if (ids.limb_geoms.empty())
    throw std::runtime_error(path + ": the " + limb.name + " (" + limb.link_list() + ") has no geom that collides");
  if (ids.platform_geoms.empty())
    throw std::runtime_error(path + ": the scene has no colliding geom named platform*");
  return s;
}

}  // namespace limbmpc::sim
