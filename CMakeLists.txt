cmake_minimum_required(VERSION 3.25)
# C is enabled because LLVM's CMake package (optional JIT) needs it.
project(norm VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A project that adds norm with add_subdirectory() keeps its own build type
# and does not need doctest or Google Benchmark.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(NORM_BUILD_TESTS "Build the unit and golden tests" ${PROJECT_IS_TOP_LEVEL})
option(NORM_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(NORM_BUILD_EXAMPLES "Build examples/embed" ${PROJECT_IS_TOP_LEVEL})
option(NORM_BUILD_PYTHON "Build the Python module (python3-pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(NORM_INSTALL "Install rules for norm (cmake --install)" ${PROJECT_IS_TOP_LEVEL})
option(NORM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(NORM_NATIVE "Compile with -march=native (benchmarks only)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(NormWarnings)
include(Antlr)

find_package(fmt REQUIRED)

# Internal headers are named from the source root ("runtime/rete.h"). The
# root is an include directory of norm's own targets only (a directory
# property, inherited by the subfolders): a project that links norm::runtime
# or norm::compiler sees include/ and nothing else.
include_directories(${PROJECT_SOURCE_DIR})
# The libraries the Python module links are position-independent;
# -fno-semantic-interposition keeps their calls inlinable as in an executable.
set(NORM_PIC_OPTIONS -fno-semantic-interposition)

if(NORM_FUZZ)
  # Instrument every project library for the fuzzer (coverage + sanitizers).
  # float-cast-overflow is named although `undefined` holds it in clang 14:
  # a double from input converted to an integer out of range is the
  # undefined behaviour input can reach most easily. Every report aborts.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

add_subdirectory(runtime)
add_subdirectory(sim)
add_subdirectory(nav)
add_subdirectory(experiment)
add_subdirectory(compiler)
add_subdirectory(tools/norm)
if(NORM_BUILD_EXAMPLES)
  add_subdirectory(examples/embed)
endif()
if(NORM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(NORM_INSTALL)
  include(NormInstall)
endif()

if(NORM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NORM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NORM_FUZZ)
  add_subdirectory(fuzz)
endif()
