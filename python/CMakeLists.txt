# The Python module (import limbmpc): limbmpc/_core (pybind11) plus the
# package's Python files, assembled in build/python/limbmpc so that
# PYTHONPATH=build/python works; `cmake --install` puts the package in
# LIMBMPC_PYTHON_INSTALL_DIR. Built for LIMBMPC_PYTHON (/usr/bin/python3:
# Debian's python3-numpy, -pandas, -pytest are for it).
set(PYBIND11_FINDPYTHON ON)
foreach(var Python_EXECUTABLE Python3_EXECUTABLE PYTHON_EXECUTABLE)
  if(NOT DEFINED ${var})
    set(${var} ${LIMBMPC_PYTHON})
  endif()
endforeach()
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "limbmpc: the Python module is NOT built: it needs pybind11 and Python's headers for "
                  "${LIMBMPC_PYTHON} (Debian: apt-get install pybind11-dev python3-dev python3-numpy). "
                  "Configure with -DLIMBMPC_BUILD_PYTHON=OFF to silence this.")
  set(LIMBMPC_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(LIMBMPC_PYTHON_BUILT ON PARENT_SCOPE)
set(LIMBMPC_PYTHON_INTERPRETER ${Python_EXECUTABLE} PARENT_SCOPE)

set(package_dir ${CMAKE_BINARY_DIR}/python/limbmpc)
# NO_EXTRAS: without pybind11's link-time optimisation, which made every
# relink take minutes and bought nothing measurable (the work is in the
# static libraries); symbols hidden as pybind11 advises.
pybind11_add_module(limbmpc_python MODULE NO_EXTRAS
  src/module.cpp src/config_bindings.cpp src/trial_bindings.cpp src/controller_bindings.cpp src/env_bindings.cpp)
target_link_libraries(limbmpc_python PRIVATE limbmpc_experiment limbmpc_render limbmpc_warnings)
set_target_properties(limbmpc_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      UNITY_BUILD OFF CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The package's Python files, copied beside _core (a changed file re-copies on the next build).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/limbmpc/*.py)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS limbmpc_python LIBRARY DESTINATION ${LIMBMPC_PYTHON_INSTALL_DIR}/limbmpc)
install(FILES ${package_files} DESTINATION ${LIMBMPC_PYTHON_INSTALL_DIR}/limbmpc)
