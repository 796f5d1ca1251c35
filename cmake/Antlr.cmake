# Generates the C++ lexer and parser from a grammar at build time (nothing
# generated is committed). Uses Debian's `antlr4` tool and runtime.
find_program(ANTLR4_TOOL antlr4 REQUIRED)
find_package(antlr4-runtime REQUIRED)

# norm_antlr_generate(<grammar.g4> <namespace> <out-var-sources> <out-var-dir>)
function(norm_antlr_generate grammar ns out_sources out_dir)
  get_filename_component(base ${grammar} NAME_WE)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/antlr_${base})
  set(generated
    ${dir}/${base}Lexer.cpp ${dir}/${base}Lexer.h
    ${dir}/${base}Parser.cpp ${dir}/${base}Parser.h)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-listener -no-visitor -package ${ns}
            -o ${dir} -Xexact-output-dir ${grammar}
    DEPENDS ${grammar}
    COMMENT "ANTLR: generating the ${base} parser"
    VERBATIM)
  set(${out_sources} ${generated} PARENT_SCOPE)
  set(${out_dir} ${dir} PARENT_SCOPE)
endfunction()
