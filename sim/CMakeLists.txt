# The simulator: the world, scenario files, the crowd, the followed person,
# the robot's base and perception. It uses nothing of the compiler but its
# "did you mean" helper, and nothing of the runtime.
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
add_library(norm_sim geometry.cc world.cc yaml.cc xml.cc scenario.cc crowd.cc perception.cc pedsim.cc robot.cc occupancy.cc)
pkg_check_modules(EXPAT REQUIRED IMPORTED_TARGET expat)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
target_link_libraries(norm_sim PUBLIC norm_diag PRIVATE PkgConfig::YAML PkgConfig::EXPAT PkgConfig::PNG)
norm_warnings(norm_sim)
# The crowd's step and the wall queries are the simulation's inner loops:
# -O3 in every build type (IEEE arithmetic unchanged, so the same runs bit
# for bit; errno is never read, so sqrt is one instruction).
set_source_files_properties(crowd.cc world.cc geometry.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
