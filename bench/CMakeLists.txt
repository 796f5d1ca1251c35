find_package(benchmark REQUIRED)
add_library(norm_bench_gen generate.cc)
target_link_libraries(norm_bench_gen PUBLIC fmt::fmt)
norm_warnings(norm_bench_gen)

add_executable(norm_gen_base gen_base_main.cc)
target_link_libraries(norm_gen_base PRIVATE norm_bench_gen)
norm_warnings(norm_gen_base)

add_executable(norm_check_bench check_bench.cc)
target_link_libraries(norm_check_bench PRIVATE norm_rete norm_bench_gen benchmark::benchmark)
target_compile_definitions(norm_check_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_check_bench)

add_executable(norm_analysis_bench analysis_bench.cc)
target_link_libraries(norm_analysis_bench PRIVATE norm_analysis norm_bench_gen benchmark::benchmark)
target_compile_definitions(norm_analysis_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_analysis_bench)

add_executable(norm_runtime_bench runtime_bench.cc)
target_link_libraries(norm_runtime_bench PRIVATE norm_analysis norm_rete norm_bench_gen benchmark::benchmark)
target_compile_definitions(norm_runtime_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_runtime_bench)

add_executable(norm_crowd_bench crowd_bench.cc)
target_link_libraries(norm_crowd_bench PRIVATE norm_sim norm_bench_gen benchmark::benchmark)
target_compile_definitions(norm_crowd_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_crowd_bench)

add_executable(norm_nav_bench nav_bench.cc)
target_link_libraries(norm_nav_bench PRIVATE norm_nav norm_bench_gen benchmark::benchmark)
target_compile_definitions(norm_nav_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_nav_bench)

add_executable(norm_experiment_bench experiment_bench.cc)
target_link_libraries(norm_experiment_bench PRIVATE norm_experiment norm_rete benchmark::benchmark)
target_compile_definitions(norm_experiment_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_experiment_bench)
