// Reads Soar source: the `sp {...}` productions of a .soar file, for
// `norm import soar` and for the export's self-check. Other commands
// (`source`, `watch`, `learn`, ...) are skipped with a located warning;
// `gp`, `sp` flags and right-hand functions are read as written and left to
// the importer to refuse. A syntax error skips to the next production and
// is reported as FILE:LINE:COL (code `soar-syntax`).
#pragma once

#include <vector>

#include "compiler/diag/diagnostic.h"
#include "compiler/soar/soar_ast.h"

namespace norm::soar {

// The productions of one file; every problem is in `diags`.
std::vector<Production> read_soar(FileId file, const std::string& text, DiagnosticBag& diags);

// The Soar text of a value as the exporter writes it: symbols as they are
// when Soar reads them as symbols, else `|quoted|`; numbers as written.
std::string quote_symbol(const std::string& s);

}  // namespace norm::soar
