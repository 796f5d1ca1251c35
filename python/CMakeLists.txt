# The Python module `norm` (pybind11 from Debian: pybind11-dev), over the
# public API only. `PYTHONPATH=build/python python3 -c 'import norm'`.
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter, whose python3-pytest runs the tests, unless told.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(norm_python MODULE norm_module.cc)
set_target_properties(norm_python PROPERTIES OUTPUT_NAME norm LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(norm_python PRIVATE norm_rete)
norm_warnings(norm_python)
# pybind11's headers come in as system ones; its macros still trip these.
target_compile_options(norm_python PRIVATE -Wno-shadow -Wno-old-style-cast -Wno-conversion -Wno-sign-conversion)

set(NORM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the module, relative to the prefix (Debian's layout)")
if(NORM_INSTALL)
  install(TARGETS norm_python LIBRARY DESTINATION ${NORM_PYTHON_INSTALL_DIR})
endif()

# pytest, by ctest (tests/CMakeLists.txt) with this interpreter.
set(NORM_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)
