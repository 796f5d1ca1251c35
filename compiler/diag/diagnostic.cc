#include "compiler/diag/diagnostic.h"

#include <algorithm>

namespace norm {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

Diagnostic& DiagnosticBag::report(Severity s, std::string code, Loc loc, std::string message) {
  if (auto it = opts_.per_code.find(code); it != opts_.per_code.end()) {
    if (!it->second) {  // silenced; errors of the front end cannot be silenced
      if (s != Severity::Error) {
        scratch_ = Diagnostic{};
        return scratch_;
      }
    } else if (s != Severity::Error) {
      s = *it->second;
    }
  }
  if (s == Severity::Warning && opts_.warnings_as_errors) s = Severity::Error;
  diags_.push_back(Diagnostic{s, std::move(code), std::move(message), loc, {}, {}});
  return diags_.back();
}

std::size_t DiagnosticBag::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      diags_.begin(), diags_.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

std::size_t DiagnosticBag::warning_count() const {
  return static_cast<std::size_t>(std::count_if(diags_.begin(), diags_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Warning;
  }));
}

void DiagnosticBag::sort() {
  std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    auto key = [](const Loc& l) { return std::tuple(l.file, l.line, l.col); };
    return key(a.loc) < key(b.loc);
  });
}

}  // namespace norm
