// Renders diagnostics for people (file:line:col, the source line, a caret
// under the range) and for tools (one JSON object per line).
#pragma once

#include <string>

#include "compiler/diag/diagnostic.h"

namespace norm {

std::string render_text(const Diagnostic& d, const SourceManager& sm, bool color = false);
std::string render_json(const Diagnostic& d, const SourceManager& sm);
// "1 error, 2 warnings" style summary; "" when there is nothing to say.
std::string render_summary(const DiagnosticBag& bag);

}  // namespace norm
