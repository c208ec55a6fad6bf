# Benchmarks: timing targets live here, never in ctest.
add_executable(bench_qp bench_qp.cpp)
target_link_libraries(bench_qp PRIVATE limbmpc_qp limbmpc_testsupport limbmpc_warnings)
set_target_properties(bench_qp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
