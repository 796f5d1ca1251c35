// The syntax layer's one entry point: text in, AST out. ANTLR stays behind it.
#pragma once

#include <optional>

#include "compiler/diag/diagnostic.h"
#include "compiler/syntax/ast.h"

namespace norm {

struct ParseLimits {
  // Deeper nesting of ( { << is refused before parsing: the recursive-descent
  // parser must never run out of stack on hostile input.
  std::size_t max_nesting = 64;
  // Which parser reads the file. Fast: the hand-written parser
  // (descent.h), with the ANTLR one as the fallback for files it declines,
  // which gives every diagnostic. Antlr: the ANTLR parser alone, the
  // reference descent_test.cc compares the fast one against.
  enum class Parser { Fast, Antlr } parser = Parser::Fast;
};

// Parses the file `id` of `sm`. Lexical and syntax errors go to `diags`;
// returns no AST when there were any, so later passes see only valid trees.
std::optional<ast::File> parse_file(const SourceManager& sm, FileId id, DiagnosticBag& diags,
                                    ParseLimits limits = {});

// Checks that text is UTF-8 without NUL bytes; reports `not-text` otherwise.
bool check_text(const SourceManager& sm, FileId id, DiagnosticBag& diags);

}  // namespace norm
