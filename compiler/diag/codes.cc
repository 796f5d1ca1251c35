#include "compiler/diag/codes.h"

namespace norm {

const std::vector<CodeInfo>& diagnostic_codes() {
  static const std::vector<CodeInfo> codes = {
      // reading and syntax
      {"file-not-found", Severity::Error}, {"not-a-file", Severity::Error}, {"file-too-large", Severity::Error},
      {"not-text", Severity::Error}, {"empty-file", Severity::Error}, {"syntax", Severity::Error},
      {"bad-character", Severity::Error}, {"unterminated-string", Severity::Error}, {"bad-escape", Severity::Error},
      {"bad-number", Severity::Error}, {"too-deep", Severity::Error},
      // declarations, schema, names, types
      {"unknown-module", Severity::Error}, {"import-cycle", Severity::Error}, {"duplicate-name", Severity::Error},
      {"duplicate-attribute", Severity::Error}, {"empty-enum", Severity::Error}, {"unknown-type", Severity::Error},
      {"unknown-modifier", Severity::Error}, {"bad-modifier", Severity::Error}, {"missing-default", Severity::Error},
      {"unknown-attribute", Severity::Error}, {"unknown-value", Severity::Error},
      {"unknown-constant", Severity::Error}, {"unknown-unit", Severity::Error}, {"type-mismatch", Severity::Error},
      {"unit-mismatch", Severity::Error}, {"missing-unit", Severity::Error}, {"bad-comparison", Severity::Error},
      {"bad-offset", Severity::Error},
      {"not-an-object", Severity::Error}, {"disconnected-condition", Severity::Error},
      {"unbound-variable", Severity::Error}, {"variable-type-mismatch", Severity::Error},
      {"not-writable", Severity::Error}, {"unknown-behavior", Severity::Error}, {"unknown-tier", Severity::Error},
      {"unknown-operator", Severity::Error}, {"self-preference", Severity::Error},
      {"unknown-preference", Severity::Error}, {"unknown-policy", Severity::Error},
      {"duplicate-policy", Severity::Error}, {"unknown-input", Severity::Error},
      {"missing-attribute", Severity::Error}, {"bad-test", Severity::Error}, {"unknown-pragma", Severity::Error},
      {"internal", Severity::Error},
      // lints
      {"unused-behavior", Severity::Warning}, {"no-actions", Severity::Warning},
      {"shadowed-value", Severity::Warning}, {"chatter", Severity::Warning},
      // the preference analysis
      {"conflict", Severity::Warning}, {"missing", Severity::Warning}, {"gap", Severity::Warning},
      {"unreachable", Severity::Warning}, {"dead", Severity::Warning}, {"redundant", Severity::Warning},
      {"analysis-unknown", Severity::Warning}, {"tier-override", Severity::Note},
      // Soar interoperability
      {"soar-syntax", Severity::Error}, {"soar-skipped", Severity::Warning},
      {"soar-untranslated", Severity::Warning}, {"soar-alias", Severity::Note},
      {"soar-no-operators", Severity::Error}, {"export-unsupported", Severity::Error},
  };
  return codes;
}

std::vector<std::string> adjustable_codes() {
  std::vector<std::string> out;
  for (const CodeInfo& c : diagnostic_codes())
    if (c.severity != Severity::Error) out.emplace_back(c.code);
  return out;
}

const CodeInfo* find_code(std::string_view code) {
  for (const CodeInfo& c : diagnostic_codes())
    if (c.code == code) return &c;
  return nullptr;
}

}  // namespace norm
