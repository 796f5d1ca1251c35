# Builds inside norm's tree, or on its own against an installed norm:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(norm_embed_example LANGUAGES CXX)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  find_package(norm 0.1 REQUIRED)
endif()
add_executable(norm_embed_example embed.cc)
target_link_libraries(norm_embed_example PRIVATE norm::compiler)
if(COMMAND norm_warnings)
  norm_warnings(norm_embed_example)
endif()
