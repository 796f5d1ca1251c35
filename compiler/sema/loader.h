// Private: loading a file and its imports in dependency order.
#pragma once

#include "compiler/sema/compile.h"
#include "compiler/sema/context.h"

namespace norm::sema {

// Loads the root (from disk when `text` is null) and its imports into
// cx.modules, imports first. Reports I/O, syntax and import errors.
void load_modules(Context& cx, const std::string& path, const std::string* text,
                  const CompileOptions& opts);

}  // namespace norm::sema
