#include "compiler/soar/export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "compiler/sema/units.h"

namespace norm::soar {

// reader.cc: a symbol as Soar reads it (plain, or |quoted|). Declared here,
// not by including the reader, whose Soar syntax types share names with the
// checked program's.
std::string quote_symbol(const std::string& s);

std::string soar_float(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find('e') != std::string::npos) {
    s = fmt::format("{:.17f}", v);
    while (s.size() > 2 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  }
  if (s.find('.') == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

namespace {

// Attributes Soar puts on every state: a norm attribute of these names would
// be mistaken for them.
const std::set<std::string> kSoarStateAttrs = {"io",     "superstate", "type",      "operator", "name",
                                               "epmem",  "smem",       "reward-link", "impasse", "attribute",
                                               "choices", "item",      "quiescence", "svs"};
// Variables the generated rules use themselves.
const std::set<std::string> kReservedVars = {"s", "il", "ol", "o", "o1", "o2"};
constexpr const char* kFallback = "norm*none";

// The Soar names of one production's variables.
struct Vars {
  std::vector<std::string> names;
  std::set<std::string> used;

  std::string fresh(const std::string& base) {
    std::string n = base;
    for (int k = 2; used.count(n) || kReservedVars.count(n); ++k) n = fmt::format("{}-{}", base, k);
    used.insert(n);
    return n;
  }
  Vars(const Program& p, const Production& pr) {
    names.resize(pr.vars.size());
    names[0] = "s";
    for (std::size_t i = 1; i < pr.vars.size(); ++i) {
      const Variable& v = pr.vars[i];
      // A dotted path's identifier is named after the input it reaches.
      bool object = v.type.kind == TypeKind::Object && v.type.id < p.types.size();
      names[i] = fresh(!v.name.empty() ? v.name : object ? p.types[v.type.id].name : "x");
    }
  }
  std::string var(VarId v) const { return "<" + names[v] + ">"; }
};

// Where a variable of the production is bound: the object it is read from.
struct Site {
  VarId id = kNone;
  Index type = kNone;
  Index attr = kNone;
};

std::string offset_attr(const std::string& attr, double offset) {
  std::string k = fmt::format("{}", std::fabs(offset));
  std::replace(k.begin(), k.end(), '.', 'p');
  return fmt::format("{}*{}*{}", attr, offset < 0 ? "minus" : "plus", k);
}

class Writer {
 public:
  Writer(const Program& p, DiagnosticBag& diags) : p_(p), diags_(diags) {}
  bool run(const std::string& name, const std::string& source, Export& out);

 private:
  // ---- values and tests ----
  std::string value(const Value& v) const;
  std::string test(const ValueTest& t, Vars& vars, const std::map<VarId, Site>& sites,
                   std::vector<std::string>& extra);
  std::string attr_tests(const AttrCondition& ac, Vars& vars, const std::map<VarId, Site>& sites,
                         std::vector<std::string>& extra);
  bool on_input_link(Index type, Index attr) const;
  void pattern(const Pattern& pt, bool negated, Vars& vars, const std::map<VarId, Site>& sites,
               std::vector<std::string>& extra, std::vector<std::string>& lines, const std::string& indent);
  void conditions(const std::vector<Condition>& cs, Vars& vars, const std::map<VarId, Site>& sites,
                  std::vector<std::string>& extra, std::vector<std::string>& lines, const std::string& indent);
  std::vector<std::string> lhs(const Production& pr, Vars& vars);
  // ---- productions ----
  bool single_instance(const Production& pr) const;
  void operator_rules(const Production& pr);
  void rule(const Production& pr);
  void preferences();
  void preference(const Preference& pf, const std::string& suffix);
  void fallback();
  void apply_rules();
  void shift_rules();
  void sp(const std::string& name, const std::string& doc, const std::vector<std::string>& lhs,
          const std::vector<std::string>& rhs);
  std::string unique_name(std::string n);
  bool refuse(Loc loc, const std::string& msg) {
    diags_.error("export-unsupported", loc, msg);
    ok_ = false;
    return false;
  }
  void check_supported();
  std::string schema(const std::string& name, const std::string& source) const;
  std::string readme(const std::string& name, const std::string& source) const;

  const Program& p_;
  DiagnosticBag& diags_;
  std::string text_;
  std::set<std::string> names_;
  std::set<std::tuple<Index, Index, double>> shifts_;  // object type, attribute, offset
  bool ok_ = true;
  bool instances_ = false;  // an operator proposed once per match
  bool previous_ = false;   // a condition tests ^previous or ^previous-since
};

std::string Writer::value(const Value& v) const {
  switch (v.kind) {
    case TypeKind::Bool: return v.integer ? "true" : "false";
    case TypeKind::Int: return fmt::format("{}", v.integer);
    case TypeKind::Real: return soar_float(v.real);
    case TypeKind::Enum: return quote_symbol(p_.format(v));
    case TypeKind::String: {
      std::string out = "|";
      for (char c : v.text) {
        if (c == '|' || c == '\\') out += '\\';
        out += c;
      }
      return out + "|";
    }
    case TypeKind::Object: return "nil";
  }
  return "nil";
}

bool Writer::on_input_link(Index type, Index attr) const {
  if (type != kStateType) return false;
  const Attribute& a = p_.types[kStateType].attrs[attr];
  if (a.origin == AttrOrigin::Input) return true;
  return a.origin == AttrOrigin::Builtin && (a.name == "time" || a.name == "cycle");
}

std::string Writer::test(const ValueTest& t, Vars& vars, const std::map<VarId, Site>& sites,
                         std::vector<std::string>& extra) {
  if (!t.disjuncts.empty()) {
    std::string s = "<<";
    for (const Value& v : t.disjuncts) s += " " + value(v);
    return s + " >>";
  }
  std::string operand;
  if (!t.is_var) {
    operand = value(t.value);
  } else if (t.offset == 0) {
    operand = vars.var(t.var);
  } else {
    // Soar tests no sums: an elaboration writes the shifted value beside the
    // one the variable is bound to, and the test reads it.
    auto it = sites.find(t.var);
    if (it == sites.end()) {
      refuse(t.loc, "this offset's variable is not bound where the test can read it: the Soar export writes "
                    "the shifted value beside the binding, which must be in the same negation or outside it");
      return "<x>";
    }
    const Site& site = it->second;
    std::string attr = offset_attr(p_.types[site.type].attrs[site.attr].name, t.offset);
    shifts_.insert({site.type, site.attr, t.offset});
    std::string shifted = vars.fresh(vars.names[t.var] + "-shifted");
    std::string id = on_input_link(site.type, site.attr) ? "<il>" : vars.var(site.id);
    extra.push_back(fmt::format("({} ^{} <{}>)", id, attr, shifted));
    operand = "<" + shifted + ">";
  }
  if (t.rel == Rel::Eq) return operand;
  return fmt::format("{} {}", rel_text(t.rel), operand);
}

std::string Writer::attr_tests(const AttrCondition& ac, Vars& vars, const std::map<VarId, Site>& sites,
                               std::vector<std::string>& extra) {
  if (ac.tests.empty()) return "<" + vars.fresh("any") + ">";
  if (ac.tests.size() == 1) return test(ac.tests[0], vars, sites, extra);
  std::string s = "{";
  for (const ValueTest& t : ac.tests) s += " " + test(t, vars, sites, extra);
  return s + " }";
}

// The bindings a pattern makes (where an offset's variable is read from).
void add_sites(const Pattern& pt, std::map<VarId, Site>& sites) {
  for (const AttrCondition& ac : pt.attrs)
    for (const ValueTest& t : ac.tests)
      if (t.is_var && t.binds) sites[t.var] = Site{pt.id, pt.type, ac.attr};
}

void Writer::pattern(const Pattern& pt, bool negated, Vars& vars, const std::map<VarId, Site>& sites,
                     std::vector<std::string>& extra, std::vector<std::string>& lines, const std::string& indent) {
  // A negation's own bindings, and the shifted values its offsets read, stay inside it.
  std::map<VarId, Site> local = sites;
  std::vector<std::string> inner;
  if (negated) add_sites(pt, local);
  std::vector<std::string>& shifted = negated ? inner : extra;
  std::string on_s, on_il, on_obj;
  for (const AttrCondition& ac : pt.attrs) {
    const Attribute& a = p_.types[pt.type].attrs[ac.attr];
    std::string part = fmt::format(" ^{} {}", a.name, attr_tests(ac, vars, local, shifted));
    if (pt.type != kStateType) on_obj += part;
    else if (on_input_link(pt.type, ac.attr)) on_il += part;
    else on_s += part;
  }
  std::vector<std::string> clauses;
  if (!on_s.empty()) clauses.push_back("(<s>" + on_s + ")");
  if (!on_il.empty()) clauses.push_back("(<il>" + on_il + ")");
  if (!on_obj.empty()) clauses.push_back("(" + vars.var(pt.id) + on_obj + ")");
  for (const std::string& e : inner) clauses.push_back(e);
  if (!negated) {
    for (const std::string& c : clauses) lines.push_back(indent + c);
  } else if (clauses.size() == 1) {
    lines.push_back(indent + "-" + clauses[0]);
  } else if (!clauses.empty()) {
    std::string s = indent + "-{";
    for (const std::string& c : clauses) s += " " + c;
    lines.push_back(s + " }");
  }
}

void Writer::conditions(const std::vector<Condition>& cs, Vars& vars, const std::map<VarId, Site>& sites,
                        std::vector<std::string>& extra, std::vector<std::string>& lines,
                        const std::string& indent) {
  for (const Condition& c : cs) {
    if (c.kind == Condition::Kind::NegatedConjunction) {
      std::map<VarId, Site> local = sites;
      for (const Condition& k : c.conjunction)
        if (k.kind == Condition::Kind::Positive) add_sites(k.pattern, local);
      std::vector<std::string> inner, inner_extra;
      conditions(c.conjunction, vars, local, inner_extra, inner, indent + "   ");
      lines.push_back(indent + "-{");
      for (std::string& l : inner) lines.push_back(std::move(l));
      for (std::string& e : inner_extra) lines.push_back(indent + "   " + e);
      lines.push_back(indent + "}");
      continue;
    }
    pattern(c.pattern, c.kind == Condition::Kind::Negative, vars, sites, extra, lines, indent);
  }
}

// The conditions of a production, after `(state <s> ^io.input-link <il>)`.
std::vector<std::string> Writer::lhs(const Production& pr, Vars& vars) {
  std::map<VarId, Site> sites;
  for (const Condition& c : pr.conditions)
    if (c.kind == Condition::Kind::Positive) add_sites(c.pattern, sites);
  for (const Condition& c : pr.conditions) {
    std::vector<const Condition*> todo = {&c};
    while (!todo.empty()) {
      const Condition* k = todo.back();
      todo.pop_back();
      for (const Condition& inner : k->conjunction) todo.push_back(&inner);
      if (k->pattern.type != kStateType) continue;
      for (const AttrCondition& ac : k->pattern.attrs) {
        const Attribute& a = p_.types[kStateType].attrs[ac.attr];
        if (a.origin == AttrOrigin::Builtin && a.name.rfind("previous", 0) == 0) previous_ = true;
      }
    }
  }
  std::vector<std::string> lines, extra;
  conditions(pr.conditions, vars, sites, extra, lines, "   ");
  for (const std::string& e : extra) lines.push_back("   " + e);
  return lines;
}

std::string Writer::unique_name(std::string n) {
  std::string base = n;
  for (int k = 2; names_.count(n); ++k) n = fmt::format("{}*{}", base, k);
  names_.insert(n);
  return n;
}

void Writer::sp(const std::string& name, const std::string& doc, const std::vector<std::string>& lhs,
                const std::vector<std::string>& rhs) {
  text_ += "sp {" + unique_name(name) + "\n";
  if (!doc.empty()) {
    std::string d = doc;
    std::replace(d.begin(), d.end(), '"', '\'');
    text_ += "   \"" + d + "\"\n";
  }
  for (const std::string& l : lhs) text_ += l + "\n";
  text_ += "-->\n";
  for (const std::string& r : rhs) text_ += "   " + r + "\n";
  text_ += "}\n\n";
}

// Whether every object the operator's conditions bind is one of its kind:
// an input that is not `multiple`, or a `unique` attribute tested equal.
bool Writer::single_instance(const Production& pr) const {
  std::set<VarId> objects, pinned;
  for (const Condition& c : pr.conditions) {
    if (c.kind != Condition::Kind::Positive) continue;
    const Pattern& pt = c.pattern;
    for (const AttrCondition& ac : pt.attrs) {
      const Attribute& a = p_.types[pt.type].attrs[ac.attr];
      for (const ValueTest& t : ac.tests) {
        if (pt.type == kStateType && a.type.kind == TypeKind::Object && t.is_var && t.binds && a.multiple)
          objects.insert(t.var);
        bool pins = a.unique && t.rel == Rel::Eq && !t.is_var && t.disjuncts.empty() &&
                    (a.type.kind != TypeKind::Bool || t.value.integer == 1);
        if (pins) pinned.insert(pt.id);
      }
    }
  }
  return std::all_of(objects.begin(), objects.end(), [&](VarId v) { return pinned.count(v) > 0; });
}

void Writer::operator_rules(const Production& pr) {
  Vars vars(p_, pr);
  std::vector<std::string> cond = {"   (state <s> ^io.input-link <il>)"};
  for (std::string& l : lhs(pr, vars)) cond.push_back(std::move(l));
  // The operator carries every output (the defaults with its settings) and
  // its memory writes; the generic apply rules copy them.
  std::vector<std::string> outs(p_.outputs.size());
  for (std::size_t i = 0; i < p_.outputs.size(); ++i) outs[i] = value(p_.outputs[i].default_value);
  std::map<std::string, std::string> writes;
  bool bindings = false;
  for (const Action& a : pr.actions) {
    std::string v = a.is_var ? vars.var(a.var) : value(a.value);
    bindings = bindings || a.is_var;
    if (a.kind == Action::Kind::SetOutput) outs[a.target] = v;
    else writes["memory*" + p_.types[kStateType].attrs[a.target].name] = v;
  }
  std::string params = "(<o> ^name " + quote_symbol(pr.name);
  for (std::size_t i = 0; i < p_.outputs.size(); ++i) params += fmt::format(" ^{} {}", p_.outputs[i].name, outs[i]);
  for (const auto& [attr, v] : writes) params += fmt::format(" ^{} {}", attr, v);
  params += ")";
  if (!single_instance(pr) && !bindings) {
    // Several matches are one candidate in norm: the matches elaborate one
    // flag, and one proposal tests it.
    sp("elaborate*" + pr.name + "*match", "", cond, {"(<s> ^norm*match " + quote_symbol(pr.name) + ")"});
    sp("propose*" + pr.name, pr.doc, {"   (state <s> ^norm*match " + quote_symbol(pr.name) + ")"},
       {"(<s> ^operator <o> +)", params});
    return;
  }
  if (!single_instance(pr)) instances_ = true;
  sp("propose*" + pr.name, pr.doc, cond, {"(<s> ^operator <o> +)", params});
}

void Writer::rule(const Production& pr) {
  Vars vars(p_, pr);
  std::vector<std::string> cond = {"   (state <s> ^io.input-link <il>)"};
  for (std::string& l : lhs(pr, vars)) cond.push_back(std::move(l));
  std::string rhs = "(<s>";
  for (const Action& a : pr.actions)
    rhs += fmt::format(" ^{} {}", p_.types[kStateType].attrs[a.target].name,
                       a.is_var ? vars.var(a.var) : value(a.value));
  sp("elaborate*" + pr.name, pr.doc, cond, {rhs + ")"});
}

void Writer::preference(const Preference& pf, const std::string& suffix) {
  const std::string a = p_.productions[pf.left].name;
  bool binary = pf.kind == Preference::Kind::Better || pf.kind == Preference::Kind::Indifferent;
  std::vector<std::string> cond;
  std::string name, rhs;
  if (binary) {
    const std::string b = p_.productions[pf.right].name;
    cond = {"   (state <s> ^io.input-link <il> ^operator <o1> + <o2> +)", "   (<o1> ^name " + quote_symbol(a) + ")",
            "   (<o2> ^name " + quote_symbol(b) + ")"};
    bool better = pf.kind == Preference::Kind::Better;
    name = fmt::format("prefer*{}*{}*{}", a, better ? "better" : "indifferent", b);
    rhs = fmt::format("(<s> ^operator <o1> {} <o2>)", better ? ">" : "=");
  } else {
    cond = {"   (state <s> ^io.input-link <il> ^operator <o> +)", "   (<o> ^name " + quote_symbol(a) + ")"};
    static const std::map<Preference::Kind, std::pair<const char*, const char*>> unary = {
        {Preference::Kind::Best, {"best", ">"}},       {Preference::Kind::Worst, {"worst", "<"}},
        {Preference::Kind::Reject, {"reject", "-"}},   {Preference::Kind::Require, {"require", "!"}},
        {Preference::Kind::Prohibit, {"prohibit", "~"}}, {Preference::Kind::NumericIndifferent, {"indifferent", "="}}};
    const auto& [word, sym] = unary.at(pf.kind);
    name = fmt::format("prefer*{}*{}", a, word);
    rhs = pf.kind == Preference::Kind::NumericIndifferent
              ? fmt::format("(<s> ^operator <o> = {})", soar_float(pf.weight))
              : fmt::format("(<s> ^operator <o> {})", sym);
  }
  if (pf.when != kNone) {
    const Production& w = p_.productions[pf.when];
    Vars vars(p_, w);
    for (std::string& l : lhs(w, vars)) cond.push_back(std::move(l));
    name += "*when";
  }
  sp(name + suffix, "", cond, {rhs});
}

void Writer::preferences() {
  std::set<std::pair<Index, Index>> explicit_pairs;
  for (const Preference& pf : p_.preferences) {
    preference(pf, "");
    if (pf.kind == Preference::Kind::Better || pf.kind == Preference::Kind::Indifferent) {
      explicit_pairs.insert({pf.left, pf.right});
      explicit_pairs.insert({pf.right, pf.left});
    }
  }
  // Tiers: `A > B` for A in a higher tier than B, where no explicit
  // preference (conditional ones too) relates the two, as norm decides.
  std::vector<Index> ops = p_.operators();
  for (Index a : ops)
    for (Index b : ops) {
      Index ta = p_.productions[a].tier, tb = p_.productions[b].tier;
      if (ta == kNone || tb == kNone || ta >= tb || explicit_pairs.count({a, b})) continue;
      Preference pf;
      pf.left = a;
      pf.right = b;
      preference(pf, "*tier");
    }
  if (instances_)
    sp("prefer*instances*indifferent", "the matches of one operator, proposed one by one, are one choice",
       {"   (state <s> ^operator <o1> + <o2> +)", "   (<o1> ^name <n>)", "   (<o2> ^name <n>)"},
       {"(<s> ^operator <o1> = <o2>)"});
}

void Writer::fallback() {
  Index b = p_.policies.none_behavior;
  if (b == kNone) return;
  std::string params = fmt::format("(<o> ^name {}", kFallback);
  for (std::size_t i = 0; i < p_.outputs.size(); ++i) {
    Value v = p_.outputs[i].default_value;
    for (const auto& [out, val] : p_.behaviors[b].settings)
      if (out == i) v = val;
    params += fmt::format(" ^{} {}", p_.outputs[i].name, value(v));
  }
  sp(std::string("propose*") + kFallback,
     fmt::format("on none {}: proposed always, worse than every other operator", p_.behaviors[b].name),
     {"   (state <s> ^io.input-link <il>)"}, {"(<s> ^operator <o> +)", params + ")"});
  sp(std::string("prefer*any*better*") + kFallback, "",
     {"   (state <s> ^operator <o1> + <o2> +)", fmt::format("   (<o1> ^name <> {})", kFallback),
      fmt::format("   (<o2> ^name {})", kFallback)},
     {"(<s> ^operator <o1> > <o2>)"});
}

void Writer::apply_rules() {
  for (const Output& o : p_.outputs) {
    sp("apply*output*" + o.name, "", {"   (state <s> ^operator <o> ^io.output-link <ol>)", "   (<o> ^" + o.name + " <v>)"},
       {"(<ol> ^" + o.name + " <v>)"});
    sp("apply*output*" + o.name + "*remove", "",
       {"   (state <s> ^operator <o> ^io.output-link <ol>)", "   (<o> ^" + o.name + " <v>)",
        "   (<ol> ^" + o.name + " { <old> <> <v> })"},
       {"(<ol> ^" + o.name + " <old> -)"});
  }
  for (const Attribute& a : p_.types[kStateType].attrs) {
    if (a.origin != AttrOrigin::Memory) continue;
    const std::string m = "memory*" + a.name;
    sp("apply*" + m, "", {"   (state <s> ^operator <o>)", "   (<o> ^" + m + " <v>)"},
       {"(<s> ^" + a.name + " <v> ^" + a.name + "*set true)"});
    sp("apply*" + m + "*remove", "",
       {"   (state <s> ^operator <o>)", "   (<o> ^" + m + " <v>)",
        "   (<s> ^" + a.name + "*set true ^" + a.name + " { <old> <> <v> })"},
       {"(<s> ^" + a.name + " <old> -)"});
    if (a.initial)
      sp("elaborate*" + m + "*initial", "the initial value, until an operator writes one",
         {"   (state <s> ^superstate nil -^" + a.name + "*set)"}, {"(<s> ^" + a.name + " " + value(*a.initial) + ")"});
  }
  if (!previous_) return;
  const std::string named = fmt::format("   (<o> ^name {{ <n> <> {} }})", kFallback);
  sp("apply*previous", "", {"   (state <s> ^operator <o>)", named}, {"(<s> ^previous <n>)"});
  sp("apply*previous*remove", "", {"   (state <s> ^operator <o> ^previous { <old> <> <n> })", named},
     {"(<s> ^previous <old> -)"});
  sp("apply*previous-since", "", {"   (state <s> ^operator <o> ^io.input-link.time <t>)", named, "   -(<s> ^previous <n>)"},
     {"(<s> ^previous-since <t>)"});
  sp("apply*previous-since*remove", "",
     {"   (state <s> ^operator <o> ^io.input-link.time <t> ^previous-since <old>)", named, "   -(<s> ^previous <n>)"},
     {"(<s> ^previous-since <old> -)"});
}

void Writer::shift_rules() {
  for (const auto& [type, attr, offset] : shifts_) {
    const Attribute& a = p_.types[type].attrs[attr];
    std::string shifted = offset_attr(a.name, offset);
    std::string call = fmt::format("({} <v> {})", offset < 0 ? "-" : "+",
                                   a.type.kind == TypeKind::Int ? fmt::format("{}", static_cast<long long>(std::fabs(offset)))
                                                                : soar_float(std::fabs(offset)));
    std::vector<std::string> cond;
    std::string id;
    if (type != kStateType) {
      cond = {"   (state <s> ^io.input-link.{} <x>)", "   (<x> ^" + a.name + " <v>)"};
      cond[0] = fmt::format("   (state <s> ^io.input-link.{} <x>)", p_.types[type].name);
      id = "<x>";
    } else if (on_input_link(type, attr)) {
      cond = {"   (state <s> ^io.input-link <il>)", "   (<il> ^" + a.name + " <v>)"};
      id = "<il>";
    } else {
      cond = {"   (state <s> ^superstate nil ^" + a.name + " <v>)"};
      id = "<s>";
    }
    sp("elaborate*shift*" + shifted, fmt::format("^{}{}", a.name, p_.format_offset(a.type, offset)), cond,
       {fmt::format("({} ^{} {})", id, shifted, call)});
  }
}

void Writer::check_supported() {
  if (p_.policies.tie == Policies::Tie::First)
    refuse(p_.policies.tie_loc,
           "`on tie first` has no Soar counterpart that decides in the same cycle (Soar opens a tie impasse "
           "and a substate): break the tie with preferences, or use `on tie keep-previous`, which is Soar's tie "
           "impasse");
  for (const Output& o : p_.outputs)
    if (o.name == "name")
      refuse(o.loc, "an output named `name` would be read as the operator's name on the operator that carries it");
  for (const Attribute& a : p_.types[kStateType].attrs)
    if ((a.origin == AttrOrigin::Derived || a.origin == AttrOrigin::Memory) && kSoarStateAttrs.count(a.name))
      refuse(a.loc, fmt::format("a state attribute named `{}` is Soar's own (`^{}` on every state): rename it",
                                a.name, a.name));
}


// A value as norm source writes it, at full precision.
std::string norm_value(const Program& p, const Value& v) {
  if (v.kind != TypeKind::Real) return p.format(v);
  const char* u = si_unit(v.dim);
  return *u ? fmt::format("{} {}", v.real, u) : fmt::format("{}", v.real);
}

std::string attr_decl(const Program& p, const Attribute& a) {
  std::string s = fmt::format("  ^{} {}", a.name, p.format(a.type));
  if (a.unique) s += " unique";
  if (a.optional && a.origin == AttrOrigin::Input) s += " optional";
  if (a.initial) s += " = " + norm_value(p, *a.initial);
  return s + "\n";
}

std::string Writer::schema(const std::string& name, const std::string& source) const {
  std::string s = fmt::format(
      "norm {}-schema \"The declarations of {} that its Soar export reads and writes: "
      "`norm import soar --schema` takes them.\"\n\n",
      name, source);
  for (const EnumType& e : p_.enums) {
    if (e.name == "operator" && !e.loc.known()) continue;  // built in: the operators' names
    s += "enum " + e.name + " {";
    for (const std::string& v : e.values) s += " " + v;
    s += " }\n";
  }
  const ObjectType& state = p_.types[kStateType];
  for (const Attribute& link : state.attrs) {
    if (link.origin != AttrOrigin::Input || link.type.kind != TypeKind::Object) continue;
    s += fmt::format("\ninput {}{} {{\n", link.name, link.multiple ? " multiple" : "");
    for (const Attribute& a : p_.types[link.type.id].attrs) s += attr_decl(p_, a);
    s += "}\n";
  }
  for (AttrOrigin origin : {AttrOrigin::Derived, AttrOrigin::Memory}) {
    std::string block;
    for (const Attribute& a : state.attrs)
      if (a.origin == origin) block += attr_decl(p_, a);
    if (!block.empty()) s += fmt::format("\n{} {{\n{}}}\n", origin == AttrOrigin::Derived ? "derived" : "memory", block);
  }
  s += "\noutput {\n";
  for (const Output& o : p_.outputs)
    s += fmt::format("  ^{} {} = {}\n", o.name, p_.format(o.type), norm_value(p_, o.default_value));
  return s + "}\n";
}

std::string soar_type(const Program& p, const Type& t) {
  switch (t.kind) {
    case TypeKind::Bool: return "`true` or `false`";
    case TypeKind::Int: return "an integer";
    case TypeKind::Real:
      return *si_unit(t.dim) ? fmt::format("a float, {}", si_unit(t.dim)) : std::string("a float");
    case TypeKind::Enum: {
      std::string s = "one of";
      for (const std::string& v : p.enums[t.id].values) s += " `" + v + "`";
      return s;
    }
    case TypeKind::String: return "a symbol (the string)";
    case TypeKind::Object: return "an identifier";
  }
  return "?";
}

std::string Writer::readme(const std::string& name, const std::string& source) const {
  std::string s = fmt::format(
      "# {}: Soar productions\n\nWritten by `norm export soar {}`. Load them into a Soar 9.6 agent with\n"
      "`source {}.soar` (the Soar command line, or `agent->LoadProductions(\"{}.soar\")` through SML).\n"
      "`schema.norm` holds the declarations: `norm import soar {}.soar --schema schema.norm` reads the\n"
      "productions back into norm.\n\n## What the input-link must hold\n\n"
      "Every value in SI units (metres, seconds, m/s, radians), numbers as floats. Each decision cycle:\n\n"
      "- `^time` (a float, s) and `^cycle` (an integer) on `^io.input-link`;\n",
      name, source, name, name, name);
  const ObjectType& state = p_.types[kStateType];
  for (const Attribute& link : state.attrs) {
    if (link.origin != AttrOrigin::Input || link.type.kind != TypeKind::Object) continue;
    s += fmt::format("- `^io.input-link.{}`: {}, with\n", link.name,
                     link.multiple ? "one identifier per object (zero or more)" : "one identifier");
    for (const Attribute& a : p_.types[link.type.id].attrs)
      s += fmt::format("  - `^{}`: {}{}{}\n", a.name, soar_type(p_, a.type), a.unique ? "; at most one object holds it" : "",
                       a.optional ? "; may be left out" : "");
  }
  s += "\n## What the output-link gets\n\nWhen an operator is applied, `^io.output-link` holds one value of each "
       "output, the operator's\nsetting or the default; until the first operator is applied it is empty, and "
       "the robot should\nuse the defaults:\n\n";
  for (const Output& o : p_.outputs)
    s += fmt::format("- `^{}`: {}; default {}\n", o.name, soar_type(p_, o.type), value(o.default_value));
  s += "\n## How the norm base maps to Soar\n\n"
       "- Each operator is a proposal (`propose*NAME`); the operator carries its outputs (`^max-speed ...`)\n"
       "  and memory writes (`^memory*ATTR ...`), which `apply*output*...` and `apply*memory*...` copy.\n"
       "- An operator with several matches is one candidate in norm: its matches elaborate one flag\n"
       "  (`^norm*match NAME`) and one proposal tests it. Where its actions read the match's variables,\n"
       "  it is proposed once per match with the matches indifferent (`prefer*instances*indifferent`):\n"
       "  Soar then picks one at random, where norm applies the oldest.\n"
       "- `prefer` lines are comparison rules; `when` conditions are their extra conditions; tiers are\n"
       "  the binary preferences they imply (`*tier`), except between operators an explicit one relates.\n"
       "- Rules (derived attributes) are i-supported elaborations on the top state; memory is\n"
       "  o-supported, with `^ATTR*set` marking that an operator wrote it (the initial value is an\n"
       "  elaboration until then). `^previous` and `^previous-since` are o-supported, written when an\n"
       "  operator is applied.\n"
       "- An offset (`^time >= <t> + 2 s`) reads a value an elaboration shifts (`^ATTR*plus*2`).\n"
       "- Impasses apply nothing, in both. When an operator stays selected, Soar reports an operator\n"
       "  no-change impasse beneath it; the operator stays selected and its outputs stay, as in norm.\n"
       "  The productions' file sets `soar wait-snc on`: the impasse's substate then waits, where it would\n"
       "  stack a state no-change every decision until Soar halts at `max-goal-depth`.\n";
  if (p_.policies.none_behavior != kNone)
    s += fmt::format("- `on none {}` is the operator `{}`, proposed always and worse than every other.\n",
                     p_.behaviors[p_.policies.none_behavior].name, kFallback);
  if (p_.policies.tie == Policies::Tie::Error || p_.policies.conflict == Policies::Conflict::Error)
    s += "- `on tie error` / `on conflict error` have no Soar counterpart: Soar reports the impasse, and the\n"
         "  outputs stay, as norm's do.\n";
  return s;
}

}  // namespace

bool Writer::run(const std::string& name, const std::string& source, Export& out) {
  check_supported();
  if (!ok_) return false;
  text_ = fmt::format(
      "# {}: written by `norm export soar` from {}.\n"
      "# Soar 9.6 productions; README.md beside this file gives the input-link and output-link layout.\n"
      "# Regenerate it rather than edit it: `norm check` checks the source, not this file.\n\n"
      "# An operator that stays selected (norm keeps it, and its outputs) opens an operator\n"
      "# no-change impasse; without this setting every further decision stacks a state no-change\n"
      "# beneath it, and Soar halts when the stack passes max-goal-depth (100 by default).\n"
      "soar wait-snc on\n\n",
      name, source);
  for (const Production& pr : p_.productions)
    if (pr.kind == Production::Kind::Operator) operator_rules(pr);
  for (const Production& pr : p_.productions)
    if (pr.kind == Production::Kind::Rule) rule(pr);
  preferences();
  fallback();
  apply_rules();
  shift_rules();
  if (!ok_) return false;
  out.productions = text_;
  out.schema = schema(name, source);
  out.readme = readme(name, source);
  return true;
}

bool export_soar(const Program& p, const std::string& name, const std::string& source, Export& out,
                 DiagnosticBag& diags) {
  Writer w(p, diags);
  return w.run(name, source, out);
}

}  // namespace norm::soar
