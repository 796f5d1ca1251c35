// `norm import soar`: Soar operator code as a norm base, so that `norm
// check` lints an existing agent's preference table.
//
// It reads the common shape of Soar operator code (docs/soar.md):
// proposals `(<s> ^operator <o> +) (<o> ^name NAME ...)` over the state and
// `^io.input-link`; comparison rules between named operators (binary `>`
// `<` `=`, unary `>` `<` `=` `!` `~` `-`, their other conditions becoming a
// `when`); apply rules that write `^io.output-link` (per operator, or the
// operator's own attributes copied by a generic rule) or the state
// (memory); elaborations of the state (rules of derived attributes); and the
// idioms `norm export soar` writes. The schema is inferred from the
// attributes used, or taken from a norm module (`--schema`). Every
// production or test it cannot translate is a `soar-untranslated` warning
// at its FILE:LINE, and is left out.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "compiler/diag/diagnostic.h"
#include "compiler/sema/compile.h"
#include "compiler/soar/soar_ast.h"

namespace norm::soar {

struct ImportOptions {
  std::string schema;  // "" (infer), a module path (std.perception) or a .norm file
  std::string name = "imported";  // the module name of the output
  std::string schema_import;  // how the output imports `schema` ("" = as given)
  CompileOptions compile;  // for reading the schema
};

struct Imported {
  std::string text;  // the norm source
  // Where each operator, rule and `prefer` line came from, for diagnostics
  // on the Soar text: by name, and the prefer lines in order.
  std::map<std::string, Loc> production_locs;
  std::vector<Loc> preference_locs;
  std::size_t productions_read = 0, productions_translated = 0;
};

struct SoarFile {
  FileId file = kNoFile;
  std::vector<Production> productions;
};

// Translates the productions of `files` (read by read_soar into `sm`).
// Returns false when nothing usable came out (the reasons are in `diags`).
bool import_soar(const std::vector<SoarFile>& files, const ImportOptions& opts, SourceManager& sm,
                 Imported& out, DiagnosticBag& diags);

// Points the compiled program's operators, rules and preferences at the
// Soar productions they came from.
void relocate(Program& p, const Imported& imported);

}  // namespace norm::soar
