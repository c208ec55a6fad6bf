# The hold study (issue "The goal map", item 1): programs that measure the
# closed loop of the MPC and the simulated leg around a held goal. Not part
# of the limbmpc command; built with the rest unless LIMBMPC_BUILD_STUDY=OFF.
add_executable(hold_map hold_map.cpp)
target_link_libraries(hold_map PRIVATE limbmpc_experiment limbmpc_warnings)
set_target_properties(hold_map PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/study)
limbmpc_reuse_pch(hold_map)
