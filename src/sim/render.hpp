// Off-screen rendering of the scene to PNG: an EGL surfaceless context on
// Mesa (no display, no GPU needed) and MuJoCo's own renderer, side view as in
// the paper's Fig. 1 and Fig. 3, with contact points and forces drawn.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace limbmpc::sim {

struct RenderOptions {
  int width = 1280;
  int height = 720;
  bool contact_forces = true;
  std::string camera = "side";  // a camera in the MJCF; empty for the free camera
  // Geoms drawn half transparent, so that contact forces inside them show.
  std::vector<int> translucent_geoms;
};

// Throws std::runtime_error when no EGL/OpenGL context can be made or the
// file cannot be written.
void render_png(const mjModel* m, mjData* d, const std::string& path, const RenderOptions& options = {});

}  // namespace limbmpc::sim
