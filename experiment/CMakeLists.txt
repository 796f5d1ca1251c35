# Experiments: the closed loop of runtime, simulator and navigator; the
# metrics; the tables.
add_library(norm_experiment system.cc binding.cc metrics.cc closed_loop.cc table.cc sweep.cc)
target_link_libraries(norm_experiment PUBLIC norm_runtime norm_nav norm_sim)
norm_warnings(norm_experiment)
find_package(Threads REQUIRED)
target_link_libraries(norm_experiment PRIVATE Threads::Threads)
