# The front end, one library per pipeline stage.
add_library(norm_diag diag/source.cc diag/diagnostic.cc diag/suggest.cc diag/render.cc diag/input_file.cc diag/codes.cc)
norm_public_library(norm_diag diag)
target_link_libraries(norm_diag PUBLIC fmt::fmt)
norm_warnings(norm_diag)

# The syntax layer is the only user of ANTLR: its generated code and runtime
# are private to this target.
norm_antlr_generate(${PROJECT_SOURCE_DIR}/grammar/Norm.g4 normgen NORM_GEN_SOURCES NORM_GEN_DIR)
add_library(norm_syntax_gen OBJECT ${NORM_GEN_SOURCES})
target_include_directories(norm_syntax_gen SYSTEM PUBLIC ${NORM_GEN_DIR} ${NORM_ANTLR_INCLUDE_DIRS})
target_compile_options(norm_syntax_gen PRIVATE -w)
# The generated code uses u8"" literals as char strings, which C++20 made
# char8_t: it is compiled as C++17.
set_target_properties(norm_syntax_gen PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_STANDARD 17)

add_library(norm_syntax syntax/ast.cc syntax/lexer.cc syntax/descent.cc syntax/parse.cc syntax/ast_builder.cc
            syntax/syntax_errors.cc
            $<TARGET_OBJECTS:norm_syntax_gen>)
target_include_directories(norm_syntax SYSTEM PRIVATE ${NORM_GEN_DIR} ${NORM_ANTLR_INCLUDE_DIRS})
target_link_libraries(norm_syntax PUBLIC norm_diag PRIVATE antlr4_shared)
norm_public_library(norm_syntax syntax)
norm_warnings(norm_syntax)

# The stdlib is written in the language and embedded into the binary.
file(GLOB_RECURSE NORM_STDLIB_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/stdlib/*.norm)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/stdlib_files.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/stdlib_files.cc
          -DROOT=${PROJECT_SOURCE_DIR}/stdlib -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${NORM_STDLIB_FILES} ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding the norm stdlib")

add_library(norm_sema
  sema/units.cc sema/program.cc sema/values.cc sema/loader.cc sema/declare.cc sema/schema.cc
  sema/conditions.cc sema/check_productions.cc sema/check_preferences.cc sema/check_tests.cc
  sema/lint.cc sema/pragmas.cc sema/dump.cc sema/pipeline.cc ${CMAKE_CURRENT_BINARY_DIR}/stdlib_files.cc)
target_link_libraries(norm_sema PUBLIC norm_syntax)
norm_public_library(norm_sema sema)
norm_warnings(norm_sema)

# The preference analysis: concrete matching, Soar's decision procedure, and
# the symbolic search over working memories.
add_library(norm_analysis
  analysis/wm.cc analysis/match.cc analysis/decision.cc analysis/formula.cc analysis/solver.cc
  analysis/analyze.cc analysis/screen.cc analysis/chatter.cc analysis/matrix.cc analysis/findings.cc)
target_link_libraries(norm_analysis PUBLIC norm_sema)
norm_warnings(norm_analysis)

# Lowering to the runtime's RETE network.
add_library(norm_rete rete/lower.cc rete/norm_tests.cc rete/build_network.cc)
target_link_libraries(norm_rete PUBLIC norm_sema norm_runtime)
# norm::compiler: compile_norm() and everything it needs.
norm_public_library(norm_rete compiler)
norm_warnings(norm_rete)

# Soar interoperability: the reader of Soar productions, `norm export soar`
# and `norm import soar`.
add_library(norm_soar soar/reader.cc soar/export.cc soar/import.cc soar/import_idioms.cc soar/import_schema.cc
            soar/import_emit.cc soar/import_translate.cc)
target_link_libraries(norm_soar PUBLIC norm_sema)
norm_warnings(norm_soar)
