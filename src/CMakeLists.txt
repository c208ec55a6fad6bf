# One library per layer; each links only the layers before it.
function(limbmpc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE limbmpc_warnings)
  # Position-independent: the Python module (python/) links them into a shared object.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  limbmpc_reuse_pch(${name})
endfunction()

limbmpc_library(limbmpc_common
  SOURCES common/yaml_reader.cpp common/json.cpp common/number_format.cpp common/atomic_file.cpp common/schema.cpp
          common/file_lock.cpp
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
add_dependencies(limbmpc_common limbmpc_version)
target_include_directories(limbmpc_common PUBLIC ${LIMBMPC_GENERATED})

limbmpc_library(limbmpc_limb
  SOURCES limb/limb_params.cpp limb/limb_model.cpp limb/passive_moment.cpp
          limb/linearisation.cpp limb/equilibrium.cpp limb/anthropometry.cpp limb/body_presets.cpp
          limb/leg_passive.cpp limb/riener_edrich_passive.cpp limb/anderson_passive.cpp limb/planar_leg_passive.cpp
  DEPS Eigen3::Eigen)

limbmpc_library(limbmpc_qp
  SOURCES qp/problem.cpp qp/active_set_solver.cpp qp/kkt.cpp qp/solver.cpp
          qp/nlopt_solver.cpp qp/soft_constraints.cpp
  DEPS Eigen3::Eigen NLopt::nlopt_cxx)

# Every .cpp in mpc/: a new controller is one new file (and its line in
# controller_registry.cpp), no edit here.
file(GLOB LIMBMPC_MPC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpc/*.cpp)
list(SORT LIMBMPC_MPC_SOURCES)
limbmpc_library(limbmpc_mpc
  SOURCES ${LIMBMPC_MPC_SOURCES}
  DEPS limbmpc_limb limbmpc_qp limbmpc_common)

limbmpc_library(limbmpc_sim
  SOURCES sim/mujoco_errors.cpp sim/scene.cpp sim/impedance.cpp sim/sensing.cpp sim/sensing_stage.cpp sim/angle_filter.cpp sim/world.cpp
          sim/clearance.cpp sim/human_scene.cpp sim/passive_joints.cpp sim/limb_description.cpp sim/tissue_scene.cpp
  DEPS limbmpc_limb limbmpc_common mujoco::mujoco)
target_compile_definitions(limbmpc_sim PRIVATE LIMBMPC_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
# Sources whose file-local helpers share a name with another source's in the
# same target compile on their own, outside the unity batches.
# (clearance.cpp and world.cpp: forward_call; runner.cpp and run_folder.cpp:
# host_name; cmd_view.cpp and cmd_filmstrip.cpp: kInterval, which differ.)
set_source_files_properties(sim/clearance.cpp experiment/sweep/runner.cpp cli/cmd_view.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Rendering apart (EGL off-screen, GLFW windows, libpng; ffmpeg as a child
# process), so that the physics and the experiment link none of it.
# The window (limbmpc view) only where GLFW is installed; elsewhere
# render_viewer_absent.cpp's run_viewer says what to install.
if(glfw3_FOUND)
  set(LIMBMPC_VIEWER_SOURCE sim/render_viewer.cpp)
  set(LIMBMPC_VIEWER_LIBRARY glfw)
else()
  set(LIMBMPC_VIEWER_SOURCE sim/render_viewer_absent.cpp)
  set(LIMBMPC_VIEWER_LIBRARY)
endif()
limbmpc_library(limbmpc_render
  SOURCES sim/render_egl.cpp sim/render_scene.cpp sim/render_frames.cpp sim/png_file.cpp sim/render.cpp
          sim/render_video.cpp sim/playback.cpp ${LIMBMPC_VIEWER_SOURCE}
  DEPS limbmpc_sim limbmpc_common PNG::PNG EGL::EGL ${LIMBMPC_VIEWER_LIBRARY})

# experiment/ in three parts: the config (keys, bodies, tissue, scene
# source), the protocol of one trial (world, placement, holds, paths,
# metrics, records, replay) and the sweep (expansion, run folder, manifest,
# runner, reports).
limbmpc_library(limbmpc_experiment
  SOURCES experiment/config/config.cpp experiment/config/config_schema.cpp experiment/config/config_dump.cpp
          experiment/config/human.cpp experiment/config/tissue.cpp experiment/config/scene_source.cpp
          experiment/protocol/world_setup.cpp experiment/protocol/placement.cpp experiment/protocol/hold.cpp
          experiment/protocol/path_planner.cpp experiment/protocol/trial.cpp experiment/protocol/step_monitor.cpp
          experiment/protocol/metrics.cpp experiment/protocol/trial_output.cpp experiment/protocol/replay.cpp
          experiment/protocol/model_report.cpp
          experiment/sweep/sweep.cpp experiment/sweep/manifest.cpp experiment/sweep/run_folder.cpp
          experiment/sweep/progress.cpp experiment/sweep/runner.cpp experiment/sweep/report.cpp
  DEPS limbmpc_limb limbmpc_common limbmpc_sim limbmpc_mpc)

# QP files (YAML and JSON), a library of its own so that tests and fuzzers can call it.
limbmpc_library(limbmpc_qpfile
  SOURCES cli/qp_file.cpp cli/qp_tree_json.cpp
  DEPS limbmpc_common limbmpc_qp)
target_link_libraries(limbmpc_qpfile PRIVATE nlohmann_json::nlohmann_json)

add_executable(limbmpc cli/main.cpp cli/cmd_model.cpp cli/cmd_qp.cpp cli/cmd_render.cpp cli/cmd_hold.cpp
               cli/cmd_trial.cpp cli/cmd_run.cpp cli/trial_frames.cpp cli/cmd_video.cpp cli/cmd_filmstrip.cpp cli/cmd_view.cpp
               cli/cmd_scene.cpp cli/cmd_schema.cpp)
find_package(Threads REQUIRED)
target_link_libraries(limbmpc PRIVATE Threads::Threads limbmpc_experiment limbmpc_render limbmpc_qpfile limbmpc_qp CLI11::CLI11 limbmpc_warnings)
set_target_properties(limbmpc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
limbmpc_reuse_pch(limbmpc)

# `cmake --install build --prefix P`: P/bin/limbmpc finds its scene in
# P/share/limbmpc/models (sim/scene.cpp), so a copied install needs no
# LIMBMPC_MODELS.
include(GNUInstallDirs)
install(TARGETS limbmpc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/limbmpc/models
        FILES_MATCHING PATTERN "*.xml" PATTERN "*.limb.yaml")
