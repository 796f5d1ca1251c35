// The analysis' findings as diagnostics: conflict, missing, gap,
// unreachable, dead, redundant (and tier-override notes), each with a
// witness working memory. All are warnings: -Werror and -W flags apply.
#pragma once

#include "compiler/analysis/analysis.h"
#include "compiler/diag/diagnostic.h"

namespace norm {

void report_findings(const Program& p, const Analysis& a, DiagnosticBag& diags);

}  // namespace norm
