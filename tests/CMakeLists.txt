include(GoogleTest)

# Seconds per test. Under the sanitizers (-O1, Eigen's asserts on) the
# 10,000-QP tests run about 15 times slower, longer still on a loaded machine.
if(LIMBMPC_SANITIZE)
  set(LIMBMPC_TEST_TIMEOUT 3600)
else()
  set(LIMBMPC_TEST_TIMEOUT 600)
endif()

function(limbmpc_test name)
  cmake_parse_arguments(ARG "" "FIXTURE" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main limbmpc_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  limbmpc_reuse_pch(${name} TESTS)
  target_compile_definitions(${name} PRIVATE
    LIMBMPC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LIMBMPC_BINARY="$<TARGET_FILE:limbmpc>")
  if(ARG_FIXTURE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${LIMBMPC_TEST_TIMEOUT} FIXTURES_REQUIRED ${ARG_FIXTURE})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${LIMBMPC_TEST_TIMEOUT})
  endif()
endfunction()

# Shared by tests and benchmarks: an exact reference QP solver and problem generators.
add_library(limbmpc_testsupport STATIC support/reference_qp.cpp support/qp_generators.cpp support/paper_leg.cpp)
target_include_directories(limbmpc_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(limbmpc_testsupport PUBLIC limbmpc_mpc PRIVATE limbmpc_warnings)
limbmpc_reuse_pch(limbmpc_testsupport)

limbmpc_test(test_qp
  SOURCES qp/test_known_problems.cpp qp/test_random_problems.cpp qp/test_solver_behaviour.cpp
          qp/test_backends.cpp
  DEPS limbmpc_qp limbmpc_testsupport)

# Tests that do not run under the sanitizers are registered as skipped
# (exit 77) with the reason, so that a sanitizer run shows them.
function(limbmpc_skipped_test name reason)
  add_test(NAME ${name} COMMAND sh -c "echo 'SKIPPED under LIMBMPC_SANITIZE: ${reason}'; exit 77")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

# Its own binary: it interposes malloc to count allocations.
if(LIMBMPC_SANITIZE)
  limbmpc_skipped_test(NoAllocation.SkippedUnderSanitizers
    "test_no_allocation replaces malloc, calloc and realloc, which ASan must own. Allocation-free solves are a property of the normal build")
else()
  limbmpc_test(test_no_allocation
    SOURCES alloc/test_no_allocation.cpp support/allocation_counter.cpp
    DEPS limbmpc_qp limbmpc_experiment limbmpc_testsupport)
  # The malloc interposer stays its own source: nothing else in its file, and
  # no precompiled header (nothing it does not include itself).
  set_source_files_properties(alloc/test_no_allocation.cpp support/allocation_counter.cpp
    TARGET_DIRECTORY test_no_allocation PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  set_source_files_properties(support/allocation_counter.cpp
    TARGET_DIRECTORY test_no_allocation PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

limbmpc_test(test_limb
  SOURCES limb/test_kinematics.cpp limb/test_gravity.cpp limb/test_linearisation.cpp limb/test_passive.cpp
          limb/test_anthropometry.cpp limb/test_holding_force.cpp
  DEPS limbmpc_limb limbmpc_testsupport)

limbmpc_test(test_sim
  SOURCES sim/test_world.cpp sim/test_scene.cpp sim/test_sensing_stage.cpp sim/test_angle_filter.cpp sim/test_human_scene.cpp sim/test_arm_scene.cpp
  DEPS limbmpc_experiment limbmpc_testsupport)

limbmpc_test(test_mpc
  SOURCES mpc/test_mpc.cpp mpc/test_fig2_cost.cpp mpc/test_controllers.cpp mpc/test_horizon_mpc.cpp mpc/test_model_estimator.cpp
  DEPS limbmpc_mpc limbmpc_testsupport)

limbmpc_test(test_trial
  SOURCES experiment/test_trial.cpp experiment/test_path_planner.cpp experiment/follow_contacts_controller.cpp
          experiment/test_arm_trial.cpp experiment/test_limb_file.cpp experiment/test_limb_sizes.cpp
          experiment/test_planning_trials.cpp experiment/test_step_metrics.cpp experiment/test_sensed_protocol.cpp
          experiment/test_tissue.cpp
  DEPS limbmpc_experiment)
add_dependencies(test_trial limbmpc)

limbmpc_test(test_sweep
  SOURCES experiment/test_sweep.cpp experiment/test_run_folder.cpp
  DEPS limbmpc_experiment)
add_dependencies(test_sweep limbmpc)

# compute_metrics on synthetic step records (no MuJoCo run).
limbmpc_test(test_metrics
  SOURCES experiment/test_metrics.cpp
  DEPS limbmpc_experiment)

limbmpc_test(test_config
  SOURCES experiment/test_config.cpp experiment/test_human_config.cpp experiment/test_config_schema.cpp
  DEPS limbmpc_experiment limbmpc_testsupport)

limbmpc_test(test_cli
  SOURCES cli/test_cli_model.cpp cli/test_cli_qp.cpp cli/test_cli_render.cpp cli/test_cli_hold.cpp cli/test_cli_scene.cpp
  DEPS limbmpc_experiment limbmpc_qpfile)
add_dependencies(test_cli limbmpc)

limbmpc_test(test_replay
  SOURCES experiment/test_replay.cpp
  DEPS limbmpc_experiment)

limbmpc_test(test_playback
  SOURCES render/test_playback.cpp
  DEPS limbmpc_render)

# Seeing a trial: one small stored trial (12.3 s simulated), made afresh by a
# fixture so that it always matches this build, looked at by video,
# filmstrip and view.
set(LIMBMPC_VIDEO_TRIAL ${CMAKE_CURRENT_BINARY_DIR}/video_fixture/trial)
set(LIMBMPC_VIDEO_TRIAL_ARGS "--set 'protocol.goal=[0.35,0.0]' --set protocol.hold_time=1")
add_test(NAME VideoFixture.Trial
         COMMAND bash -c "rm -rf '${LIMBMPC_VIDEO_TRIAL}' && '$<TARGET_FILE:limbmpc>' trial ${LIMBMPC_VIDEO_TRIAL_ARGS} --out '${LIMBMPC_VIDEO_TRIAL}' >/dev/null")
set_tests_properties(VideoFixture.Trial PROPERTIES FIXTURES_SETUP video_trial)
limbmpc_test(test_cli_video
  SOURCES cli/test_cli_video.cpp
  DEPS limbmpc_experiment PNG::PNG
  FIXTURE video_trial)
target_compile_definitions(test_cli_video PRIVATE LIMBMPC_VIDEO_TRIAL="${LIMBMPC_VIDEO_TRIAL}"
                           LIMBMPC_VIDEO_TRIAL_ARGS="${LIMBMPC_VIDEO_TRIAL_ARGS}")
add_dependencies(test_cli_video limbmpc)
# The window, under Xvfb (skipped where there is neither Xvfb nor a display).
add_test(NAME View.PlaysUnderXvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view.sh $<TARGET_FILE:limbmpc> ${LIMBMPC_VIDEO_TRIAL})
set_tests_properties(View.PlaysUnderXvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 FIXTURES_REQUIRED video_trial)

# A real single-node Slurm cluster runs a sweep as a job array (skips where it cannot).
if(LIMBMPC_SANITIZE)
  limbmpc_skipped_test(SlurmCluster.JobArrayEqualsOneProcess
    "it reconfigures and starts system daemons (munge, slurmctld, slurmd) and runs limbmpc as Slurm jobs, whose sanitizer reports land in job logs it does not read. The sweep code it drives runs under the sanitizers in Run.* and SmokeSweep")
else()
  add_test(NAME SlurmCluster.JobArrayEqualsOneProcess
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_cluster.sh $<TARGET_FILE:limbmpc> ${CMAKE_SOURCE_DIR})
  set_tests_properties(SlurmCluster.JobArrayEqualsOneProcess PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The CI smoke sweep through `limbmpc run`: its files, and every trial a success.
add_test(NAME SmokeSweep.RunsThroughLimbmpcRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/test_smoke_sweep.sh $<TARGET_FILE:limbmpc>
                 ${CMAKE_SOURCE_DIR}/configs/smoke_sweep.yaml smoke_run)

# An installed (and then moved) binary reads the installed scene, not the source tree's.
add_test(NAME Install.BinaryFindsItsInstalledModels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR})

# configs/README.md's two key tables (config keys, controller options) are what `limbmpc schema` prints.
add_test(NAME Schema.TheReadmesTableIsTheGeneratedOne
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/schema_table.sh $<TARGET_FILE:limbmpc>)

# Every committed run folder's trials keep their ids: limbmpc run --dry-run
# on its config.yaml gives its manifest's config and sweep hashes (no trial runs).
add_test(NAME Results.EveryCommittedTrialKeepsItsId
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_ids.py $<TARGET_FILE:limbmpc>
                 ${CMAKE_SOURCE_DIR}/results)

# Every study's results/<study>/README.md is the one its committed files give
# (scripts/study_reports.py; no trial is run).
add_test(NAME Reports.EveryStudyReportIsTheOneItsFilesGive
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_reports.sh)

# The Python module's tests (pytest under LIMBMPC_PYTHON, one ctest per file)
# and the quickstart notebook, run top to bottom.
if(LIMBMPC_PYTHON_BUILT)
  add_executable(follow_contacts_trial python/follow_contacts_trial.cpp experiment/follow_contacts_controller.cpp)
  target_link_libraries(follow_contacts_trial PRIVATE limbmpc_experiment limbmpc_warnings)
  set(python_env PYTHONPATH=${CMAKE_BINARY_DIR}/python LIMBMPC_BINARY=$<TARGET_FILE:limbmpc>
      LIMBMPC_FOLLOW_CONTACTS=$<TARGET_FILE:follow_contacts_trial> LIMBMPC_SOURCE_DIR=${CMAKE_SOURCE_DIR}
      PYTHONDONTWRITEBYTECODE=1)
  foreach(part trials controllers env errors)
    add_test(NAME Python.${part}
             COMMAND ${LIMBMPC_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Python.${part} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
  endforeach()
  add_test(NAME Install.PythonPackageFindsItsInstalledModels
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_python.sh ${CMAKE_BINARY_DIR}
                   ${LIMBMPC_PYTHON_INTERPRETER})
  find_program(LIMBMPC_JUPYTER jupyter)
  if(LIMBMPC_JUPYTER)
    add_test(NAME Python.QuickstartNotebookRuns
             COMMAND ${LIMBMPC_JUPYTER} nbconvert --to notebook --execute --ExecutePreprocessor.timeout=600
                     --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks --output quickstart.ipynb
                     ${CMAKE_SOURCE_DIR}/examples/python/quickstart.ipynb
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Python.QuickstartNotebookRuns PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
  else()
    add_test(NAME Python.QuickstartNotebookRuns
             COMMAND sh -c "echo 'SKIPPED: jupyter (Debian jupyter-nbconvert, python3-ipykernel) is not installed'; exit 77")
    set_tests_properties(Python.QuickstartNotebookRuns PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()
