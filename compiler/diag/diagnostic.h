// Diagnostics are values: every pass appends to a DiagnosticBag, and the
// driver renders them once at the end (text or JSON). Each has a stable code
// so tests, tools and -W flags can name it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diag/source.h"

namespace norm {

enum class Severity { Note, Warning, Error };
const char* severity_name(Severity s);

struct Note {
  Loc loc;  // may be unknown: then the note has no source excerpt
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;  // stable, kebab-case: "unknown-attribute"
  std::string message;
  Loc loc;
  std::vector<Note> notes;
  std::string fixit;  // a line an author can paste, or ""
};

// What the user asked for per code: -Werror, -Wno-CODE, -Werror=CODE.
struct DiagnosticOptions {
  bool warnings_as_errors = false;
  std::map<std::string, std::optional<Severity>, std::less<>> per_code;  // nullopt: silenced
};

class DiagnosticBag {
 public:
  explicit DiagnosticBag(DiagnosticOptions opts = {}) : opts_(std::move(opts)) {}

  // Adds a diagnostic after applying the options; returns it (or a scratch
  // value when silenced) so callers can attach notes.
  Diagnostic& report(Severity s, std::string code, Loc loc, std::string message);
  Diagnostic& error(std::string code, Loc loc, std::string message) {
    return report(Severity::Error, std::move(code), loc, std::move(message));
  }
  Diagnostic& warning(std::string code, Loc loc, std::string message) {
    return report(Severity::Warning, std::move(code), loc, std::move(message));
  }

  // A file's own level for a warning code (a pragma); flags given on the
  // command line for that code still win.
  void set_default(const std::string& code, std::optional<Severity> level) {
    if (!opts_.per_code.count(code)) opts_.per_code[code] = level;
  }

  const std::vector<Diagnostic>& all() const { return diags_; }
  std::size_t error_count() const;
  std::size_t warning_count() const;
  bool has_errors() const { return error_count() > 0; }
  // Sorts by file, line, column (stable for equal places).
  void sort();

 private:
  DiagnosticOptions opts_;
  std::vector<Diagnostic> diags_;
  Diagnostic scratch_;
};

}  // namespace norm
