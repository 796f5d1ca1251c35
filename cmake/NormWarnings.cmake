# Warnings are on and must stay clean for project code. Third-party headers
# (ANTLR's runtime) come in as SYSTEM includes so they do not count.
function(norm_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wconversion -Wsign-conversion
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(NORM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
