#include "tools/norm/sarif.h"

#include <algorithm>

namespace norm::cli {
namespace {

nlohmann::json location(const Loc& l, const SourceManager& sm) {
  nlohmann::json phys;
  phys["artifactLocation"]["uri"] = l.file < sm.size() ? sm.path(l.file) : "";
  if (l.known())
    phys["region"] = {{"startLine", l.line}, {"startColumn", l.col}, {"endColumn", l.col + std::max(1u, l.len)}};
  return {{"physicalLocation", phys}};
}

}  // namespace

void Sarif::add(const DiagnosticBag& diags, const SourceManager& sm) {
  for (const Diagnostic& d : diags.all()) {
    if (std::find(rules_.begin(), rules_.end(), d.code) == rules_.end()) rules_.push_back(d.code);
    nlohmann::json r;
    r["ruleId"] = d.code;
    r["level"] = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
    r["message"]["text"] = d.fixit.empty() ? d.message : d.message + "\nfix: " + d.fixit;
    r["locations"] = nlohmann::json::array();
    if (d.loc.file != kNoFile) r["locations"].push_back(location(d.loc, sm));
    r["relatedLocations"] = nlohmann::json::array();
    for (const Note& n : d.notes)
      if (n.loc.file != kNoFile) {
        nlohmann::json rl = location(n.loc, sm);
        rl["message"]["text"] = n.message;
        r["relatedLocations"].push_back(rl);
      }
    results_.push_back(r);
  }
}

std::string Sarif::str() const {
  nlohmann::json rules = nlohmann::json::array();
  for (const std::string& id : rules_) rules.push_back({{"id", id}});
  nlohmann::json log = {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs",
       {{{"tool", {{"driver", {{"name", "norm"}, {"version", "0.1.0"}, {"rules", rules}}}}},
         {"results", results_}}}}};
  return log.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace norm::cli
