# The navigator: the global planner, the waypoint, and the MPPI controller
# (Eigen inside mppi.cc only: no header of it includes Eigen).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(norm_nav planner.cc waypoint.cc mppi.cc worker_pool.cc)
target_link_libraries(norm_nav PUBLIC norm_sim PRIVATE Eigen3::Eigen)
norm_warnings(norm_nav)
set_source_files_properties(mppi.cc PROPERTIES COMPILE_OPTIONS "-O3")
find_package(Threads REQUIRED)
target_link_libraries(norm_nav PRIVATE Threads::Threads)
