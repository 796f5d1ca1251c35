// Lowering: the checked program becomes a RETE network (runtime/network.h).
// Alpha memories are shared between conditions with the same attribute and
// constant tests; join nodes and memories are shared between productions
// whose condition prefixes are the same; conditions are reordered for
// selectivity within the order their variables allow.
#pragma once

#include "compiler/diag/source.h"
#include "compiler/sema/program.h"
#include "runtime/network.h"

namespace norm {

struct LowerOptions {
  bool reorder = true;  // selectivity reordering (off: the checked order)
  bool share = true;    // share beta nodes across productions
};

// `sm` (may be null) gives the file names of source locations.
rt::Network lower(const Program& p, const SourceManager* sm, const LowerOptions& opts = {});

}  // namespace norm
