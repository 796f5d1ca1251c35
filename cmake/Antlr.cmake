# Generates the C++ lexer and parser from a grammar at build time (nothing
# generated is committed). Uses Debian's `antlr4` tool and runtime.
find_program(ANTLR4_TOOL antlr4 REQUIRED)
find_package(antlr4-runtime REQUIRED)

# Debian's ANTLR 4.9 umbrella header pulls in misc/InterpreterDataReader.h,
# which clang rejects (it default-constructs a Vocabulary whose default
# constructor is deleted) and which nothing of ours uses. A filtered copy of
# the umbrella header goes first on the include path so clang builds (the
# fuzzer) compile too.
set(NORM_ANTLR_RUNTIME_DIR /usr/include/antlr4-runtime)
set(NORM_ANTLR_SHIM_DIR ${CMAKE_BINARY_DIR}/antlr_shim)
file(READ ${NORM_ANTLR_RUNTIME_DIR}/antlr4-runtime.h umbrella)
string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" umbrella "${umbrella}")
file(WRITE ${NORM_ANTLR_SHIM_DIR}/antlr4-runtime.h.tmp "${umbrella}")
# Rewritten only when it changes, so a re-configure does not rebuild the parser.
file(COPY_FILE ${NORM_ANTLR_SHIM_DIR}/antlr4-runtime.h.tmp ${NORM_ANTLR_SHIM_DIR}/antlr4-runtime.h
     ONLY_IF_DIFFERENT)
set(NORM_ANTLR_INCLUDE_DIRS ${NORM_ANTLR_SHIM_DIR} ${NORM_ANTLR_RUNTIME_DIR})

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
