# The fuzz targets' entry functions (fuzz_targets.hpp), shared by the
# libFuzzer binaries and the corpus replay.
add_library(limbmpc_fuzz_targets STATIC fuzz_targets.cpp)
target_include_directories(limbmpc_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(limbmpc_fuzz_targets PUBLIC limbmpc_experiment limbmpc_qpfile PRIVATE limbmpc_warnings)
limbmpc_reuse_pch(limbmpc_fuzz_targets)

set(LIMBMPC_FUZZ_TARGETS config sweep qp)

if(LIMBMPC_FUZZ)
  foreach(target IN LISTS LIMBMPC_FUZZ_TARGETS)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE LIMBMPC_FUZZ_TARGET=${target}_target)
    target_link_libraries(fuzz_${target} PRIVATE limbmpc_fuzz_targets limbmpc_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    limbmpc_reuse_pch(fuzz_${target})
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()

# Every committed corpus entry and regression input, replayed by ctest.
if(LIMBMPC_BUILD_TESTS)
  add_executable(fuzz_replay replay_main.cpp)
  target_link_libraries(fuzz_replay PRIVATE limbmpc_fuzz_targets limbmpc_warnings)
  limbmpc_reuse_pch(fuzz_replay)
  foreach(target IN LISTS LIMBMPC_FUZZ_TARGETS)
    add_test(NAME FuzzReplay.${target}
             COMMAND fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(FuzzReplay.${target} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
