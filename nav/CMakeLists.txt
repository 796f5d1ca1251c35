# The navigator: the global planner, the waypoint, the MPPI controller and
# the velocity smoother (Eigen inside mppi.cc only: no header of it includes Eigen).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(norm_nav planner.cc waypoint.cc mppi.cc worker_pool.cc velocity_smoother.cc nav2_params.cc)
target_link_libraries(norm_nav PUBLIC norm_sim PRIVATE Eigen3::Eigen)
norm_warnings(norm_nav)
# The kernel's loops vectorize only without trapping math (selects, float to
# int) and errno (sqrt); no code here reads floating-point flags or errno.
set_source_files_properties(mppi.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math;-fno-math-errno")
find_package(Threads REQUIRED)
target_link_libraries(norm_nav PRIVATE Threads::Threads)
