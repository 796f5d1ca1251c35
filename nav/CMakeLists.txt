# The navigator: the global planner (and, to come, the MPPI controller).
add_library(norm_nav planner.cc waypoint.cc)
target_link_libraries(norm_nav PUBLIC norm_sim)
norm_warnings(norm_nav)
