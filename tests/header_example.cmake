# Writes OUT: the example in the comment at the top of IN (include/norm/
# agent.h, the lines after "Example" that start with "//   "), inside a
# main() with the headers it needs, so that the build compiles the example
# exactly as the header shows it.
file(STRINGS ${IN} lines)
set(body "")
set(in_example FALSE)
foreach(line IN LISTS lines)
  if(line MATCHES "^// Example")
    set(in_example TRUE)
  elseif(in_example AND line MATCHES "^//   (.*)$")
    string(APPEND body "  ${CMAKE_MATCH_1}\n")
  elseif(in_example)
    break()
  endif()
endforeach()
if(body STREQUAL "")
  message(FATAL_ERROR "${IN}: no example (\"// Example\" followed by \"//   \" lines)")
endif()
file(WRITE ${OUT}.tmp "// Generated from ${IN} by tests/header_example.cmake.\n#include <cstdio>\n#include <string>\n\n"
     "#include \"norm/agent.h\"\n#include \"norm/compile.h\"\n\nint main() {\n${body}  return 0;\n}\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
