// `norm export soar`: a checked norm base as Soar 9.6 productions.
//
// The layout (docs/soar.md): perception on `^io.input-link`, one identifier
// per input object (`^environment`, `^agent` ...), numbers as floats in SI
// units, enum values as symbols, `^time` and `^cycle` on the input-link too;
// the outputs on `^io.output-link`; derived and memory attributes, and
// `^previous` / `^previous-since`, on the top state. Each operator is a
// proposal that carries its outputs and memory writes as attributes of the
// operator, which a few generic apply rules copy; preferences are
// comparison rules; tiers are the binary preferences they imply.
#pragma once

#include <string>

#include "compiler/diag/diagnostic.h"
#include "compiler/sema/program.h"

namespace norm::soar {

struct Export {
  std::string productions;  // the .soar text
  std::string schema;       // schema.norm: enums, inputs, derived, memory, outputs
  std::string readme;       // README.md: how to load it, what the input-link holds
};

// `name`: the base's name (the .soar file's stem), `source`: the .norm file
// it came from (named in the headers). Refusals are `export-unsupported`
// errors at the construct; then nothing is returned.
bool export_soar(const Program& p, const std::string& name, const std::string& source, Export& out,
                 DiagnosticBag& diags);

// A number as Soar reads a float: shortest round trip, always with a point.
std::string soar_float(double v);

}  // namespace norm::soar
