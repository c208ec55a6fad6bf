include(GoogleTest)

function(limbmpc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main limbmpc_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    LIMBMPC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LIMBMPC_BINARY="$<TARGET_FILE:limbmpc>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

limbmpc_test(test_limb
  SOURCES limb/test_kinematics.cpp limb/test_gravity.cpp limb/test_linearisation.cpp
  DEPS limbmpc_limb)

limbmpc_test(test_config
  SOURCES experiment/test_config.cpp
  DEPS limbmpc_experiment)

limbmpc_test(test_cli
  SOURCES cli/test_cli_model.cpp
  DEPS limbmpc_experiment)
add_dependencies(test_cli limbmpc)
