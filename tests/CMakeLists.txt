find_package(doctest REQUIRED)

# Unit tests live beside the code they test (foo.cc / foo_test.cc).
file(GLOB_RECURSE NORM_UNIT_TESTS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/compiler/*_test.cc ${PROJECT_SOURCE_DIR}/runtime/*_test.cc
     ${PROJECT_SOURCE_DIR}/sim/*_test.cc ${PROJECT_SOURCE_DIR}/nav/*_test.cc
     ${PROJECT_SOURCE_DIR}/experiment/*_test.cc
     ${PROJECT_SOURCE_DIR}/tests/unit/*_test.cc)
add_executable(norm_unit_tests unit/main.cc ${NORM_UNIT_TESTS})
target_link_libraries(norm_unit_tests PRIVATE norm_analysis norm_rete norm_sim norm_nav norm_experiment doctest::doctest)
target_compile_definitions(norm_unit_tests PRIVATE
  NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NORM_BINARY="$<TARGET_FILE:norm>")
norm_warnings(norm_unit_tests)
add_dependencies(norm_unit_tests norm)
add_test(NAME unit COMMAND norm_unit_tests)

# Golden tests: one folder per case with the input, the command's arguments
# (file `args`, default "check input.norm") and the expected output
# (`expected`), which tools/update-golden.sh regenerates from the tool.
file(GLOB NORM_GOLDEN_CASES LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*)
foreach(dir ${NORM_GOLDEN_CASES})
  if(IS_DIRECTORY ${dir})
    get_filename_component(case ${dir} NAME)
    add_test(NAME golden/${case}
             COMMAND ${CMAKE_COMMAND} -DNORM=$<TARGET_FILE:norm> -DDIR=${dir}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_case.cmake)
  endif()
endforeach()

# The shipped norm files must check clean (warnings allowed).
file(GLOB NORM_SHIPPED CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/norms/*.norm ${PROJECT_SOURCE_DIR}/examples/*/*.norm)
foreach(f ${NORM_SHIPPED})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
  add_test(NAME check/${rel} COMMAND norm check ${f})
  # and their `test` blocks pass
  add_test(NAME test/${rel} COMMAND norm test ${f})
endforeach()

# A short fuzz run of the front end, when clang's libFuzzer is available.
find_program(NORM_CLANGXX clang++-14)
if(NORM_CLANGXX AND EXISTS /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a)
  add_test(NAME fuzz/front-end-smoke
           COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz.sh 300 ${CMAKE_BINARY_DIR}/fuzz-build 40000)
  set_tests_properties(fuzz/front-end-smoke PROPERTIES TIMEOUT 1200 LABELS fuzz)
endif()

# The embedding example runs and decides as the norms say.
add_test(NAME example/embed COMMAND norm_embed_example ${PROJECT_SOURCE_DIR}/norms/social-speed-complete.norm)
set_tests_properties(example/embed PROPERTIES PASS_REGULAR_EXPRESSION
  "distance 1.0 m: follow .*max-speed 0.4 m/s.*distance 4.5 m: pursuit .*max-speed 1 m/s.*distance 6.5 m: corridor-pursuit")

# The experiment's HTML report, opened in headless Chromium.
add_test(NAME report/chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/report-test)
set_tests_properties(report/chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
