# Benchmarks: timing targets live here, never in ctest.
add_executable(bench_qp bench_qp.cpp)
target_link_libraries(bench_qp PRIVATE limbmpc_qp limbmpc_experiment limbmpc_testsupport limbmpc_warnings)
set_target_properties(bench_qp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
limbmpc_reuse_pch(bench_qp)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE limbmpc_experiment limbmpc_warnings)
target_compile_definitions(bench_sim PRIVATE LIMBMPC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
limbmpc_reuse_pch(bench_sim)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE limbmpc_experiment limbmpc_render limbmpc_warnings)
set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
limbmpc_reuse_pch(bench_render)

add_executable(bench_scene bench_scene.cpp)
target_link_libraries(bench_scene PRIVATE limbmpc_sim limbmpc_warnings)
set_target_properties(bench_scene PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
limbmpc_reuse_pch(bench_scene)
