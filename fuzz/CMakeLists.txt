# Configure with clang and -DNORM_FUZZ=ON (tools/fuzz.sh does this): the
# project's libraries are instrumented for coverage and sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NORM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
add_executable(norm_front_end_fuzz front_end_fuzz.cc)
target_link_libraries(norm_front_end_fuzz PRIVATE norm_analysis norm_rete)
target_compile_options(norm_front_end_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(norm_front_end_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(norm_normc_fuzz normc_fuzz.cc)
target_link_libraries(norm_normc_fuzz PRIVATE norm_runtime)
target_compile_options(norm_normc_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(norm_normc_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(norm_scenario_fuzz scenario_fuzz.cc)
target_link_libraries(norm_scenario_fuzz PRIVATE norm_sim)
target_compile_options(norm_scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(norm_scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(norm_json_fuzz json_fuzz.cc)
target_link_libraries(norm_json_fuzz PRIVATE norm_cli_io norm_rete)
target_compile_definitions(norm_json_fuzz PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(norm_json_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(norm_json_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(norm_pgm_fuzz pgm_fuzz.cc)
target_link_libraries(norm_pgm_fuzz PRIVATE norm_sim)
target_compile_options(norm_pgm_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(norm_pgm_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
