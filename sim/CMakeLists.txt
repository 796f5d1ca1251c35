# The simulator: the world, scenario files, (to come) the crowd, the
# followed person and perception. It uses nothing of the compiler but its
# "did you mean" helper, and nothing of the runtime.
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
add_library(norm_sim geometry.cc world.cc yaml.cc scenario.cc crowd.cc perception.cc pedsim.cc robot.cc occupancy.cc)
target_include_directories(norm_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(norm_sim PUBLIC norm_diag PRIVATE PkgConfig::YAML)
norm_warnings(norm_sim)
