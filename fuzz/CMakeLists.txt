# Configure with clang and -DNORM_FUZZ=ON (tools/fuzz.sh does this): the
# project's libraries are instrumented for coverage and sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NORM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

# norm_<name>_fuzz from <name>_fuzz.cc, linked with the given libraries.
function(norm_fuzz_target name)
  add_executable(norm_${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(norm_${name}_fuzz PRIVATE ${ARGN})
  target_compile_definitions(norm_${name}_fuzz PRIVATE NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(norm_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(norm_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

norm_fuzz_target(front_end norm_analysis norm_rete)  # the front end, lowering and the runtime
norm_fuzz_target(normc norm_runtime)                 # the .normc reader
norm_fuzz_target(scenario norm_sim)                  # scenario YAML, pedsim XML, the crowd
norm_fuzz_target(json norm_cli_io norm_rete)         # frames and run records (norm run, merge)
norm_fuzz_target(pgm norm_sim)                       # the map reader's PGM parser
