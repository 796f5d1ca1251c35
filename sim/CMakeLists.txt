# The simulator: the world, (to come) the crowd, the followed person and
# perception. Depends on nothing of the compiler or the runtime.
add_library(norm_sim geometry.cc world.cc)
target_include_directories(norm_sim PUBLIC ${PROJECT_SOURCE_DIR})
norm_warnings(norm_sim)
