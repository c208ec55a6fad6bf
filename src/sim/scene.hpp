// The MuJoCo scene: the compiled model of models/supine_human.xml and the ids
// of everything the experiment touches. Flat and explicit, like MuJoCo's own
// C API: a Scene is shared read-only; each trial owns its mjData.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/limb_description.hpp"

namespace limbmpc::sim {

struct PaddleIds {
  int body = -1, geom = -1;
  int joint_x = -1, joint_z = -1, joint_pitch = -1;
  int qpos_x = -1, qpos_z = -1, qpos_pitch = -1;  // addresses in qpos
  int dof_x = -1, dof_z = -1, dof_pitch = -1;     // addresses in qvel / qfrc
  int tissue_joint = -1, qpos_tissue = -1;        // the sprung face under it (sim/tissue_scene.hpp); -1: none
  double mass = 0.0;
  double half_thickness = 0.0;  // box half size along its face normal
  std::array<double, 3> origin{};  // body position at qpos = 0
};

struct SceneIds {
  const LimbDescription* limb = nullptr;          // the names these ids were found by
  int base = -1;                                  // the free trunk body (pelvis)
  int root_qpos = -1;                             // its free joint
  std::vector<int> links;                         // link bodies, proximal first
  std::vector<int> joints;                        // the hinge turning each link
  std::vector<int> joint_qpos;
  int distal = -1;                                // body carried by the last link (foot, hand); -1: none
  int distal_joint = -1, distal_qpos = -1;        // its hinge, or -1 when welded
  std::vector<PaddleIds> paddles;                 // the limb's, in its order
  // Geoms that take part in collisions (contype or conaffinity set): those
  // of the limb's links and distal body, and those named platform*.
  std::vector<int> limb_geoms;
  std::vector<int> platform_geoms;
  std::vector<char> is_limb_geom, is_platform_geom;  // per geom
  std::vector<int> limb_visual_geoms;             // every geom of the limb's bodies (rendering)
  int link_count() const { return static_cast<int>(links.size()); }
  int paddle_count() const { return static_cast<int>(paddles.size()); }
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

class Scene {
 public:
  // Throws std::runtime_error with MuJoCo's message when the file does not
  // compile, and names any body, joint or geom of `limb` (or the platform)
  // that the file lacks.
  static Scene load(const std::string& path, const LimbDescription& limb = right_leg());
  // The same from MJCF text in memory (a generated scene); `name` labels
  // errors and path(). The text may not include other files.
  static Scene from_text(const std::string& xml, const std::string& name, const LimbDescription& limb = right_leg());

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  const SceneIds& ids() const { return ids_; }
  const std::string& path() const { return path_; }
  DataPtr make_data() const { return DataPtr(mj_makeData(model_.get())); }

 private:
  static Scene from_model(mjModel* raw, const std::string& path, const LimbDescription& limb);

  ModelPtr model_;
  SceneIds ids_;
  std::string path_;
};

// An MJCF file compiled inside a guarded call; null with MuJoCo's message
// in `error` when it does not compile.
ModelPtr load_mjcf(const std::string& path, std::string& error);

// Where the built-in models are: $LIMBMPC_MODELS, else share/limbmpc/models
// beside an installed binary, else the source tree's models/.
std::string models_dir();
// The default scene file, models_dir()/supine_human.xml.
std::string default_scene_path();
// The built-in scene of a limb: supine_human.xml (the leg) or
// supine_human_arm.xml (the arm articulated, the legs welded).
std::string default_scene_path(const LimbDescription& limb);

}  // namespace limbmpc::sim
