// The fast parser: a hand-written recursive-descent parser of grammar/
// Norm.g4 that builds the AST directly, with the tree and source places the
// ANTLR parser and ast_builder.cc give. It handles well-formed files only:
// at the first thing the grammar or the AST builder would report (a lexical
// or syntax error, a bad offset, a number out of range, nesting past the
// limit) it declines, and parse_file() parses the file again with ANTLR,
// whose diagnostics are the reference. The ANTLR parse grows faster than
// the file (2.7 s for 10,000 operators against 0.12 s for 1,000); this one
// is linear. descent_test.cc checks the two give equal trees.
#pragma once

#include <optional>

#include "compiler/diag/source.h"
#include "compiler/syntax/ast.h"

namespace norm::syntax {

// The AST of file `id`, or nothing if the file has anything to report.
std::optional<ast::File> parse_descent(const SourceManager& sm, FileId id, std::size_t max_nesting);

}  // namespace norm::syntax
