// The importer's working model (internal to compiler/soar): productions as
// (id ^attr tests) triples with the role of every variable, what the
// productions tell of the schema, and the translator that writes norm text.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/soar/import.h"

namespace norm::soar {

// A production or test that has no norm counterpart: reported, left out.
struct Untranslated {
  Loc loc;
  std::string why;
};

struct Triple {
  std::string id;  // a variable's name; "#N" for a path's intermediate identifiers
  std::string attr;
  std::vector<ValueTest> values;  // empty: any value
  bool absent = false;            // -^attr
  Loc loc;
};

struct NCond {
  Condition::Kind kind = Condition::Kind::Positive;
  bool state = false;
  std::string id;  // Positive, Negative: the condition's identifier variable
  std::vector<Triple> triples;  // Positive, Negative: one Soar condition
  std::vector<NCond> conj;      // Conjunction
  Loc loc;
};

struct Role {
  enum class Kind : unsigned char { State, Io, InputLink, OutputLink, Object, Candidate, Selected } kind;
  std::string input;  // Object: the input-link attribute
};
// The role of `parent ^attr <var>`, if it has one. `is_id`: some condition
// tests the variable's attributes (an input-link attribute that holds a
// value, not an identifier, is an attribute of the input `input-link`).
std::optional<Role> child_role(const Role& parent, const std::string& attr, bool acceptable, bool is_id);

// Names and text, as norm source writes them.
bool norm_keyword(const std::string& s);
bool plain_name(const std::string& s);   // [a-zA-Z][a-zA-Z0-9_-]*
std::string quoted(const std::string& s);  // a norm string in double quotes, its quotes and backslashes escaped

struct Rule {
  enum class Kind : unsigned char { Propose, Compare, Apply, Elaborate } kind = Kind::Elaborate;
  const Production* sp = nullptr;
  std::vector<NCond> lhs;
  std::string state;
  std::map<std::string, Role> roles;
  std::set<std::string> ids;  // variables some condition tests the attributes of
  bool consumed = false;  // read as an idiom (apply rules, the exporter's elaborations)
  bool dropped = false;   // refused: reported and left out
};
Rule read_rule(const Production& sp, int& fresh);
// Every triple of a rule's conditions, at every depth of negation.
std::vector<const Triple*> all_triples(const Rule& r);

// What the productions (or the schema) say of one attribute.
struct AttrInfo {
  std::vector<std::string> symbols;  // in order of appearance
  bool numbers = false, floats = false, ordered = false, strings = false;
  bool from_schema = false;
  TypeKind kind = TypeKind::Real;
  Dim dim = Dim::Number;
  std::string enum_name;                  // Enum
  std::vector<std::string> enum_values;   // Enum, from the schema
  bool unique = false, optional = false;
  std::string first_value;                // an output's first written value (norm text)
  std::optional<std::string> initial;     // memory: norm text
  bool derived = false, memory = false;
  Loc loc;
};

struct InputInfo {
  std::map<std::string, AttrInfo> attrs;
  std::vector<std::string> order;
  bool multiple = false, from_schema = false;
};

// One norm operator being built from a proposal.
struct OperatorOut {
  std::string name;
  std::string soar_name;
  std::string doc;
  std::string conditions;
  std::vector<std::pair<std::string, std::string>> outputs;  // ^attr value
  std::vector<std::pair<std::string, std::string>> memory;   // ^attr value
  Loc loc;
};

class Importer {
 public:
  Importer(const ImportOptions& opts, SourceManager& sm, DiagnosticBag& diags)
      : opts_(opts), sm_(sm), diags_(diags) {}
  bool run(const std::vector<SoarFile>& files, Imported& out);

 private:
  friend struct Walk;
  void skip(const Untranslated& u, const Production& sp);
  // import_idioms.cc: apply rules, the exporter's idioms
  void collect(Rule& r);
  void collect_apply(Rule& r);
  void collect_elaboration(Rule& r);
  // import_schema.cc
  AttrInfo& state_attr(const std::string& name);
  AttrInfo& output_attr(const std::string& name);
  InputInfo& input(const std::string& name);
  bool load_schema();
  void observe(Rule& r);
  void observe_test(const Test& t, AttrInfo& a);
  void observe_writes();
  AttrInfo* attr_at(const Role& role, const std::string& attr, Loc loc);
  void settle_types();
  std::string declarations() const;
  // import_emit.cc
  std::string value(const Sym& s, const AttrInfo& a) const;
  std::string var(const std::string& soar_var) const;
  std::string test(const Test& t, const AttrInfo& a) const;
  std::string triple_tests(const Triple& t, const AttrInfo& a) const;
  const AttrInfo& info(const Role& role, const std::string& attr, Loc loc);
  std::string conditions(const std::vector<NCond>& cs, std::map<std::string, Role> roles);
  void pieces(const NCond& c, const std::map<std::string, Role>& roles,
              std::vector<std::pair<std::string, std::string>>& out, std::vector<std::string>& absent);
  static void collapse_paths(std::vector<std::pair<std::string, std::string>>& pieces);
  std::string lhs(const Rule& r, const std::set<const Triple*>& skipped = {});
  std::string unique_name(const std::string& base);
  bool candidate_names(const Triple& t, std::vector<std::string>& out);
  void propose(Rule& r);
  void compare(Rule& r);
  void elaborate(Rule& r);
  std::string rhs_value(const RhsValue& v, const AttrInfo& a) const;
  std::string emit(Imported& out);

  const ImportOptions& opts_;
  SourceManager& sm_;
  DiagnosticBag& diags_;
  std::vector<Rule> rules_;
  std::optional<Program> schema_;
  std::map<std::string, InputInfo> inputs_;
  std::vector<std::string> input_order_;
  std::map<std::string, AttrInfo> state_;   // derived and memory attributes
  std::vector<std::string> state_order_;
  std::map<std::string, AttrInfo> outputs_;
  std::vector<std::string> output_order_;
  std::map<std::string, std::string> param_output_;  // operator attribute -> output (generic apply rules)
  std::map<std::string, std::string> param_memory_;  // operator attribute -> memory attribute
  std::map<std::string, std::vector<std::pair<std::string, RhsValue>>> apply_outputs_;  // operator -> ^out value
  std::map<std::string, std::vector<std::pair<std::string, RhsValue>>> apply_memory_;
  std::map<std::string, std::vector<Rule*>> matches_;  // ^norm*match NAME: its elaborations
  std::map<std::string, std::pair<std::string, double>> shift_attrs_;  // A*plus*K -> (A, +K)
  std::map<std::string, Sym> initial_;  // memory attribute -> its initial value
  std::map<std::string, Sym> first_output_;  // output -> the first value written
  const std::set<const Triple*>* skip_ = nullptr;            // while translating one rule
  const std::set<std::string>* ids_ = nullptr;
  const std::map<std::string, std::string>* shifted_ = nullptr;
  int fresh_ = 0;
  std::vector<OperatorOut> operators_;
  std::map<std::string, std::vector<std::string>> aliases_;  // Soar operator name -> norm names
  struct RuleOut {
    std::string name, text;
    Loc loc;
  };
  std::vector<RuleOut> rules_out_;  // rule declarations
  std::vector<std::pair<std::string, Loc>> prefers_;         // prefer lines
  std::optional<OperatorOut> fallback_;
  std::set<std::string> names_;  // operators, rules and behaviors written
  std::size_t translated_ = 0;
};

}  // namespace norm::soar
