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

add_executable(norm_thesis_cycles thesis_cycles_main.cc)
target_link_libraries(norm_thesis_cycles PRIVATE norm_rete)
target_compile_definitions(norm_thesis_cycles PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
norm_warnings(norm_thesis_cycles)

add_executable(norm_front_end front_end_main.cc)
target_link_libraries(norm_front_end PRIVATE norm_rete norm_bench_gen)
norm_warnings(norm_front_end)

add_executable(norm_scale_cycles scale_cycles_main.cc)
target_link_libraries(norm_scale_cycles PRIVATE norm_rete norm_bench_gen)
norm_warnings(norm_scale_cycles)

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

# norm against Soar 9.6 in the same run (bench/soar_bench.cc): only when
# given a Soar build (`-DNORM_SOAR_HOME=<Soar>/out`, the folder with
# include/ and libSoar.so; docs/runtime.md section 7). Nothing else needs it.
set(NORM_SOAR_HOME "" CACHE PATH "a Soar 9.6 build's out/ folder, for norm_soar_bench")
if(NORM_SOAR_HOME)
  find_library(NORM_SOAR_LIB Soar PATHS ${NORM_SOAR_HOME} NO_DEFAULT_PATH REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(norm_soar_bench soar_bench.cc)
  target_include_directories(norm_soar_bench SYSTEM PRIVATE ${NORM_SOAR_HOME}/include)
  target_link_libraries(norm_soar_bench PRIVATE norm_soar norm_rete ${NORM_SOAR_LIB} Threads::Threads ${CMAKE_DL_LIBS})
  set_target_properties(norm_soar_bench PROPERTIES BUILD_RPATH ${NORM_SOAR_HOME})
  target_compile_definitions(norm_soar_bench PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  norm_warnings(norm_soar_bench)
  # The same Soar, against norm on random frames (bench/soar_compare.cc).
  add_executable(norm_soar_compare soar_compare.cc)
  target_include_directories(norm_soar_compare SYSTEM PRIVATE ${NORM_SOAR_HOME}/include)
  target_link_libraries(norm_soar_compare PRIVATE norm_soar norm_rete ${NORM_SOAR_LIB} Threads::Threads ${CMAKE_DL_LIBS})
  set_target_properties(norm_soar_compare PROPERTIES BUILD_RPATH ${NORM_SOAR_HOME})
  norm_warnings(norm_soar_compare)
endif()
