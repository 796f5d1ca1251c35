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

# A library of the installed package (norm::<name>): position-independent, so
# the Python module can link it, and seeing include/ from outside (the
# public headers) and the source root only from inside (the directory's
# include_directories).
function(norm_public_library target name)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_compile_options(${target} PRIVATE ${NORM_PIC_OPTIONS})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  add_library(norm::${name} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY NORM_PUBLIC_LIBRARIES ${target})
endfunction()
