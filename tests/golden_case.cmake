# Runs one golden case: `norm <args>` in the case folder (standard input from
# its file `stdin`, else /dev/null); compares stdout,
# then stderr, then the exit code with the file `expected`. With -DUPDATE=1
# it writes `expected` instead (review the diff before committing).
set(args "check input.norm")
if(EXISTS ${DIR}/args)
  file(READ ${DIR}/args args)
  string(STRIP "${args}" args)
endif()
separate_arguments(arglist UNIX_COMMAND "${args}")
# A case's file `stdin`, if any, is the command's standard input.
set(input /dev/null)
if(EXISTS ${DIR}/stdin)
  set(input ${DIR}/stdin)
endif()
execute_process(COMMAND ${NORM} ${arglist} WORKING_DIRECTORY ${DIR} INPUT_FILE ${input}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc
                ENCODING NONE)
set(actual "${out}${err}exit: ${rc}\n")
if(UPDATE)
  file(WRITE ${DIR}/expected "${actual}")
  return()
endif()
if(NOT EXISTS ${DIR}/expected)
  message(FATAL_ERROR "no expected output in ${DIR}; run tools/update-golden.sh")
endif()
file(READ ${DIR}/expected expected)
if(NOT actual STREQUAL expected)
  message(FATAL_ERROR "output differs from ${DIR}/expected\n--- expected\n${expected}--- actual\n${actual}")
endif()
