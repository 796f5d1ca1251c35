#include "compiler/sema/dump.h"

#include <fmt/format.h>

namespace norm {
namespace {

class Dumper {
 public:
  explicit Dumper(const Program& p) : p_(p) {}

  std::string var(const Production& pr, VarId v) const {
    const Variable& x = pr.vars[v];
    if (v == 0) return x.name.empty() ? "<s>" : fmt::format("<{}>", x.name);
    return x.name.empty() ? fmt::format("<_{}>", v) : fmt::format("<{}>", x.name);
  }

  std::string test(const Production& pr, const ValueTest& t) const {
    std::string rhs;
    if (t.is_var) rhs = var(pr, t.var) + p_.format_offset(pr.vars[t.var].type, t.offset);
    else if (!t.disjuncts.empty()) {
      rhs = "<<";
      for (const Value& v : t.disjuncts) rhs += " " + p_.format(v);
      rhs += " >>";
      return rhs;
    } else rhs = p_.format(t.value);
    if (t.binds) return rhs;
    return fmt::format("{} {}", rel_text(t.rel), rhs);
  }

  void conditions(const Production& pr, const std::vector<Condition>& cs, int depth) {
    std::string ind(static_cast<std::size_t>(2 * depth), ' ');
    for (const Condition& c : cs) {
      if (c.kind == Condition::Kind::NegatedConjunction) {
        out_ += ind + "-{\n";
        conditions(pr, c.conjunction, depth + 1);
        out_ += ind + "}\n";
        continue;
      }
      std::string line = ind + (c.kind == Condition::Kind::Negative ? "-(" : "(") + var(pr, c.pattern.id);
      const ObjectType& t = p_.types[c.pattern.type];
      for (const AttrCondition& a : c.pattern.attrs) {
        line += " ^" + t.attrs[a.attr].name;
        if (a.tests.size() == 1) line += " " + test(pr, a.tests[0]);
        else {
          line += " {";
          for (const ValueTest& vt : a.tests) line += " " + test(pr, vt);
          line += " }";
        }
      }
      out_ += line + ")\n";
    }
  }

  void production(const Production& pr) {
    const char* kind = pr.kind == Production::Kind::Operator ? "operator"
                       : pr.kind == Production::Kind::Rule  ? "rule"
                                                            : "condition";
    out_ += fmt::format("{} {}", kind, pr.name);
    if (pr.tier != kNone) out_ += " in " + p_.tiers[pr.tier];
    if (!pr.doc.empty()) out_ += fmt::format(" \"{}\"", pr.doc);
    out_ += "\n  vars:";
    for (std::size_t v = 0; v < pr.vars.size(); ++v)
      out_ += fmt::format(" {}:{}", var(pr, static_cast<VarId>(v)), p_.format(pr.vars[v].type));
    out_ += "\n";
    conditions(pr, pr.conditions, 1);
    for (const Action& a : pr.actions) {
      std::string target = a.kind == Action::Kind::SetOutput
                               ? "output ^" + p_.outputs[a.target].name
                               : fmt::format("{} ^{}", a.kind == Action::Kind::WriteMemory ? "memory" : "derived",
                                             p_.types[kStateType].attrs[a.target].name);
      std::string val = a.is_var ? var(pr, a.var) : p_.format(a.value);
      std::string from = a.behavior != kNone ? fmt::format("  (from {})", p_.behaviors[a.behavior].name) : "";
      out_ += fmt::format("  --> {} {}{}\n", target, val, from);
    }
  }

  std::string run() {
    out_ += fmt::format("module {}", p_.module.empty() ? "(unnamed)" : p_.module);
    if (!p_.doc.empty()) out_ += fmt::format(" \"{}\"", p_.doc);
    out_ += "\n";
    for (const EnumType& e : p_.enums) {
      out_ += "enum " + e.name + " {";
      for (const std::string& v : e.values) out_ += " " + v;
      out_ += " }\n";
    }
    for (const ObjectType& t : p_.types) {
      out_ += "type " + t.name + "\n";
      for (const Attribute& a : t.attrs) {
        static const char* origin[] = {"input", "derived", "memory", "builtin"};
        out_ += fmt::format("  ^{} {} {}", a.name, p_.format(a.type), origin[static_cast<int>(a.origin)]);
        if (a.multiple) out_ += " multiple";
        if (a.unique) out_ += " unique";
        if (a.optional) out_ += " optional";
        if (a.initial) out_ += " = " + p_.format(*a.initial);
        out_ += "\n";
      }
    }
    for (const Output& o : p_.outputs)
      out_ += fmt::format("output ^{} {} = {}\n", o.name, p_.format(o.type), p_.format(o.default_value));
    for (const Behavior& b : p_.behaviors) {
      out_ += "behavior " + b.name + " {";
      for (const auto& [o, v] : b.settings) out_ += fmt::format(" ^{} {}", p_.outputs[o].name, p_.format(v));
      out_ += " }\n";
    }
    if (!p_.tiers.empty()) {
      out_ += "tiers";
      for (std::size_t i = 0; i < p_.tiers.size(); ++i) out_ += (i ? " > " : " ") + p_.tiers[i];
      out_ += "\n";
    }
    for (const Production& pr : p_.productions) production(pr);
    for (const Preference& pf : p_.preferences) {
      std::string line = "prefer " + p_.productions[pf.left].name + " " + preference_kind_text(pf.kind);
      if (pf.right != kNone) line += " " + p_.productions[pf.right].name;
      if (pf.kind == Preference::Kind::NumericIndifferent) line += fmt::format(" {:g}", pf.weight);
      if (pf.when != kNone) line += " when " + p_.productions[pf.when].name;
      out_ += line + "\n";
    }
    const Policies& ps = p_.policies;
    static const char* tie[] = {"keep-previous", "first", "error"};
    static const char* conflict[] = {"keep-previous", "error"};
    out_ += fmt::format("on tie {}\non conflict {}\non none {}\n", tie[static_cast<int>(ps.tie)],
                        conflict[static_cast<int>(ps.conflict)],
                        ps.none_keep_previous        ? "keep-previous"
                        : ps.none_behavior != kNone ? p_.behaviors[ps.none_behavior].name
                                                    : "(impasse)");
    for (const UnitTest& t : p_.tests) {
      out_ += fmt::format("test \"{}\"\n", t.name);
      for (const UnitTest::Step& s : t.steps) {
        switch (s.kind) {
          case UnitTest::Step::Kind::Given:
            out_ += "  given";
            if (s.time) out_ += fmt::format(" at {:g} s", *s.time);
            for (const UnitTest::Object& o : s.objects) {
              out_ += " (" + p_.types[o.type].name;
              for (const auto& [a, v] : o.attrs)
                out_ += fmt::format(" ^{} {}", p_.types[o.type].attrs[a].name, p_.format(v));
              out_ += ")";
            }
            out_ += "\n";
            break;
          case UnitTest::Step::Kind::ExpectOperator:
            out_ += "  expect " + p_.productions[s.target].name + "\n";
            break;
          case UnitTest::Step::Kind::ExpectOutput:
            out_ += fmt::format("  expect ^{} {}\n", p_.outputs[s.target].name, p_.format(s.value));
            break;
          case UnitTest::Step::Kind::ExpectImpasse: {
            static const char* kinds[] = {"tie", "conflict", "none", "constraint-failure"};
            out_ += fmt::format("  expect impasse {}", kinds[static_cast<int>(s.impasse)]);
            if (!s.candidates.empty()) {
              out_ += " {";
              for (Index c : s.candidates) out_ += " " + p_.productions[c].name;
              out_ += " }";
            }
            out_ += "\n";
            break;
          }
        }
      }
    }
    return out_;
  }

 private:
  const Program& p_;
  std::string out_;
};

}  // namespace

std::string dump_program(const Program& p) { return Dumper(p).run(); }

}  // namespace norm
