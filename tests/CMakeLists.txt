find_package(doctest REQUIRED)

# Unit tests live beside the code they test (foo.cc / foo_test.cc).
file(GLOB_RECURSE NORM_UNIT_TESTS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/compiler/*_test.cc ${PROJECT_SOURCE_DIR}/runtime/*_test.cc
     ${PROJECT_SOURCE_DIR}/sim/*_test.cc ${PROJECT_SOURCE_DIR}/nav/*_test.cc
     ${PROJECT_SOURCE_DIR}/experiment/*_test.cc
     ${PROJECT_SOURCE_DIR}/tools/norm/*_test.cc
     ${PROJECT_SOURCE_DIR}/tests/unit/*_test.cc)
add_executable(norm_unit_tests unit/main.cc ${NORM_UNIT_TESTS})
target_link_libraries(norm_unit_tests PRIVATE norm_soar norm_analysis norm_rete norm_sim norm_nav norm_experiment norm_cli_io
                      norm_bench_gen doctest::doctest)
target_compile_definitions(norm_unit_tests PRIVATE
  NORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NORM_BINARY="$<TARGET_FILE:norm>")
norm_warnings(norm_unit_tests)
add_dependencies(norm_unit_tests norm)
# Every doctest case is its own ctest test (unit/<case name>), listed by
# `norm_unit_tests --list-test-cases` after each build of it
# (tests/discover_unit_tests.cmake), so that a failure names its case and
# `ctest -j` spreads the cases over the cores; each has a timeout.
set(NORM_UNIT_CTEST ${CMAKE_CURRENT_BINARY_DIR}/norm_unit_tests_cases.cmake)
add_custom_command(TARGET norm_unit_tests POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:norm_unit_tests> -DOUT=${NORM_UNIT_CTEST}
          -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/discover_unit_tests.cmake
  BYPRODUCTS ${NORM_UNIT_CTEST}
  COMMENT "Listing the unit test cases for ctest")
# Before the first build there is no list yet: one test says so.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/norm_unit_tests_include.cmake
     "if(EXISTS \"${NORM_UNIT_CTEST}\")\n  include(\"${NORM_UNIT_CTEST}\")\n"
     "else()\n  add_test(unit/NOT_BUILT norm_unit_tests_not_built)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/norm_unit_tests_include.cmake)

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

# Short fuzz runs of all five targets, when clang's libFuzzer is available:
# a fixed seed, a fresh corpus and no old artifacts each time, and a minimum
# number of executed inputs (tools/fuzz.sh fails on a crash, on the
# fuzzer's own failure, and on a run that executed fewer inputs). They share
# one instrumented build, so they run one after another (RESOURCE_LOCK).
find_program(NORM_CLANGXX clang++-14)
if(NORM_CLANGXX AND EXISTS /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a)
  foreach(target front_end normc scenario json pgm)
    string(REPLACE "_" "-" name ${target})
    add_test(NAME fuzz/${name}-smoke
             COMMAND ${CMAKE_COMMAND} -E env TARGET=${target}
                     ${PROJECT_SOURCE_DIR}/tools/fuzz.sh 120 ${CMAKE_BINARY_DIR}/fuzz-build 4000)
    set_tests_properties(fuzz/${name}-smoke PROPERTIES TIMEOUT 1200 LABELS fuzz RESOURCE_LOCK fuzz-build)
  endforeach()
endif()

# The golden bad-input cases and the readers' worst cases through a norm
# built with ASan + UBSan (float-cast-overflow included), in the fuzz
# targets' instrumented build: any sanitizer report fails it.
if(NORM_CLANGXX)
  add_test(NAME sanitize/bad-input COMMAND ${PROJECT_SOURCE_DIR}/tools/sanitize.sh ${CMAKE_BINARY_DIR}/fuzz-build)
  set_tests_properties(sanitize/bad-input PROPERTIES TIMEOUT 2400 LABELS fuzz RESOURCE_LOCK fuzz-build)
endif()

# The embedding example runs and decides as the norms say.
if(TARGET norm_embed_example)
  add_test(NAME example/embed COMMAND norm_embed_example ${PROJECT_SOURCE_DIR}/norms/social-speed-complete.norm)
  set_tests_properties(example/embed PROPERTIES PASS_REGULAR_EXPRESSION
    "distance 1.0 m: follow .*max-speed 0.4 m/s.*distance 4.5 m: pursuit .*max-speed 1 m/s.*distance 6.5 m: corridor-pursuit")
endif()

# The experiment's HTML report, opened in headless Chromium.
add_test(NAME report/chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/report-test)
set_tests_properties(report/chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Every reader's worst case under a 1 GiB memory cap gets a clear error
# naming its limit; and the readers are linear (100 k elements each <= 2 s).
add_test(NAME readers/limits
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.py $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/limits-test)
set_tests_properties(readers/limits PROPERTIES TIMEOUT 900)
add_test(NAME readers/growth
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/reader_growth.py $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/growth-test)
# alone on the machine: it times the readers
set_tests_properties(readers/growth PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# An interrupted sweep keeps its finished records and resumes from them.
add_test(NAME experiment/interrupt
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt-test)
set_tests_properties(experiment/interrupt PROPERTIES TIMEOUT 600 PROCESSORS 2)

# Sweeps on a cluster engine: a one-node Slurm cluster brought up on this
# machine (job array + dependent merge), and GNU parallel on the local
# cores; both must equal the unsharded sweep record for record. Skipped
# (77) only where the packages are missing outside CI (.ci/run sets
# NORM_REQUIRE_SLURM=1, so there a missing package fails).
foreach(engine slurm parallel)
  add_test(NAME cluster/${engine}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${engine}_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${engine}-test)
  set_tests_properties(cluster/${engine} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2 LABELS cluster)
endforeach()

# docs/results.md is generated from the committed run records in docs/runs/:
# regenerating it must give the same page (tools/results.sh --check).
add_test(NAME results/drift COMMAND ${CMAKE_COMMAND} -E env NORM=$<TARGET_FILE:norm>
         ${PROJECT_SOURCE_DIR}/tools/results.sh --check)

# docs/chatter.md likewise, from docs/runs/chatter-*.jsonl.
add_test(NAME results/chatter-drift
         COMMAND sh -c "python3 '${PROJECT_SOURCE_DIR}/tools/chatter-table.py' --page '${PROJECT_SOURCE_DIR}/docs/runs/chatter-corrected.jsonl' '${PROJECT_SOURCE_DIR}/docs/runs/chatter-stable.jsonl' | diff -u '${PROJECT_SOURCE_DIR}/docs/chatter.md' -")

# The Python module, by pytest (python/tests), with Debian's interpreter.
if(TARGET norm_python)
  add_test(NAME python/pytest
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:norm_python> NORM_ROOT=${PROJECT_SOURCE_DIR}
                   NORM_BINARY=$<TARGET_FILE:norm>
                   ${NORM_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  # alone on the machine: one case measures that compile() releases the GIL
  set_tests_properties(python/pytest PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The example at the top of include/norm/agent.h, compiled as it is written
# (against the public headers only) and run from the source root.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/header_example.cc
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/include/norm/agent.h
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/header_example.cc -P ${CMAKE_CURRENT_SOURCE_DIR}/header_example.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/include/norm/agent.h ${CMAKE_CURRENT_SOURCE_DIR}/header_example.cmake
  COMMENT "Extracting the example of norm/agent.h")
add_executable(norm_header_example ${CMAKE_CURRENT_BINARY_DIR}/header_example.cc)
target_link_libraries(norm_header_example PRIVATE norm::compiler)
norm_warnings(norm_header_example)
add_test(NAME example/header COMMAND norm_header_example WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(example/header PROPERTIES PASS_REGULAR_EXPRESSION "^pursuit\n$")

# Installed into a temporary prefix, norm is usable from outside: find_package,
# pkg-config, the defaults from any directory, the Python module.
add_test(NAME install/find-package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install-test ${NORM_PYTHON})
set_tests_properties(install/find-package PROPERTIES TIMEOUT 900 PROCESSORS 2)

# A pedsim_ros scenario with a followed person runs in the experiment.
add_test(NAME experiment/pedsim
         COMMAND norm experiment -q --no-report --systems norms --seeds 1 --samples 300
                 -o ${CMAKE_CURRENT_BINARY_DIR}/pedsim-experiment ${PROJECT_SOURCE_DIR}/examples/pedsim/corridor-follow.xml)
set_tests_properties(experiment/pedsim PROPERTIES PASS_REGULAR_EXPRESSION "corridor-follow.xml +norms +1 ")

# `norm test --format=junit` against the JUnit XML schema (xmllint).
add_test(NAME test/junit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/junit_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/junit-test)

# `norm export soar` and `norm import soar` from the command line: the base
# read back decides as the source.
add_test(NAME soar/export-import
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soar_cli_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/soar-cli-test)

# The documentation stands alone: links that resolve, no outside drafts.
add_test(NAME docs/standalone COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py ${PROJECT_SOURCE_DIR})

# The robot in `norm sim --record`; everyone's position with --trace-people.
add_test(NAME sim/record-robot-and-people
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/record_test.sh $<TARGET_FILE:norm> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/record-test)
