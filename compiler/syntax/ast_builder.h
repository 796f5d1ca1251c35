// Private to the syntax layer: parse tree -> AST.
#pragma once

#include <optional>

#include "NormParser.h"
#include "compiler/diag/diagnostic.h"
#include "compiler/syntax/ast.h"

namespace norm::syntax {

std::optional<ast::File> build_ast(normgen::NormParser::FileContext* tree, FileId file,
                                   DiagnosticBag& diags);

}  // namespace norm::syntax
