// Apply rules and the exporter's idioms: what the operators write, the
// elaborations that make one candidate of several matches, shifted values
// for offsets, and memory's initial values.
#include <fmt/format.h>

#include <cstdlib>
#include <set>

#include "compiler/soar/import_model.h"

namespace norm::soar {
namespace {

bool structural_state_attr(const std::string& a) {
  return a == "io" || a == "operator" || a == "superstate" || a == "type" || a == "previous" ||
         a == "previous-since" || (a.size() > 4 && a.compare(a.size() - 4, 4, "*set") == 0);
}

std::optional<std::string> var_of(const RhsValue& v) {
  if (!v.is_call && v.value.kind == Sym::Kind::Var) return v.value.text;
  return std::nullopt;
}

}  // namespace

void Importer::collect(Rule& r) {
  if (r.kind == Rule::Kind::Apply) collect_apply(r);
  if (r.kind == Rule::Kind::Elaborate) collect_elaboration(r);
}

// An apply rule: `(state <s> ^operator <o>) (<o> ^name N)` with writes to
// the output-link or the state, or a generic one that copies an attribute
// of the operator (`(<o> ^P <v>) --> (<ol> ^P <v>)`).
void Importer::collect_apply(Rule& r) {
  r.consumed = true;
  std::vector<std::string> ops;  // the operators it applies to: `^name x` or `^name << x y >>`
  std::map<std::string, std::string> param_of;  // variable -> operator attribute
  std::set<std::string> removed;  // state attributes whose old value the rule removes (it tests them)
  for (const Action& a : r.sp->actions)
    for (const Action::Attr& at : a.attrs)
      for (const RhsPref& v : at.values)
        if (v.pref == "-" && !a.is_call && a.id.text == r.state) removed.insert(at.path[0].text);
  for (const NCond& c : r.lhs) {
    if (c.kind != Condition::Kind::Positive) continue;
    for (const Triple& t : c.triples) {
      auto role = r.roles.find(t.id);
      if (role == r.roles.end()) throw Untranslated{t.loc, "an apply rule that tests more than the operator"};
      using K = Role::Kind;
      if (role->second.kind == K::Selected) {
        for (const ValueTest& v : t.values) {
          const Test& x = v.test;
          if (t.attr == "name" && x.kind == Test::Kind::Plain && x.operand.kind == Sym::Kind::Symbol)
            ops.push_back(x.operand.text);
          else if (t.attr == "name" && x.kind == Test::Kind::Disjunction)
            for (const Sym& d : x.disjuncts) ops.push_back(d.text);
          else if (x.kind == Test::Kind::Plain && x.operand.kind == Sym::Kind::Var)
            param_of[x.operand.text] = t.attr;
        }
        continue;
      }
      bool fine = role->second.kind == K::Io || role->second.kind == K::OutputLink ||
                  role->second.kind == K::InputLink ||
                  (role->second.kind == K::State && (structural_state_attr(t.attr) || removed.count(t.attr)));
      if (!fine)
        throw Untranslated{t.loc, fmt::format("an apply rule that tests `^{}`: only the operator's name and "
                                              "attributes are read (the rest of a norm operator is its proposal)",
                                              t.attr)};
    }
  }
  for (const Action& a : r.sp->actions) {
    if (a.is_call) throw Untranslated{a.loc, fmt::format("the call `({} ...)`", a.call.function)};
    auto role = r.roles.find(a.id.text);
    bool to_output = role != r.roles.end() && role->second.kind == Role::Kind::OutputLink;
    bool to_state = role != r.roles.end() && role->second.kind == Role::Kind::State;
    if (!to_output && !to_state)
      throw Untranslated{a.loc, "an apply rule that writes other than the output-link or the state"};
    for (const Action::Attr& at : a.attrs) {
      const std::string& attr = at.path[0].text;
      if (to_output && schema_ && !outputs_.count(attr))
        throw Untranslated{at.loc, fmt::format("the schema has no output `^{}`", attr)};
      for (const RhsPref& v : at.values) {
        if (v.pref == "-") continue;  // the old value's removal: norm replaces it
        if (to_state && structural_state_attr(attr)) continue;
        if (at.path.size() != 1 || (!v.pref.empty() && v.pref != "+"))
          throw Untranslated{at.loc, "a write other than `^attr value`"};
        std::optional<std::string> var = var_of(v.value);
        if (var && param_of.count(*var)) {
          (to_output ? param_output_ : param_memory_)[param_of[*var]] = attr;
        } else if (!v.value.is_call && !var && !ops.empty()) {
          for (const std::string& op : ops) (to_output ? apply_outputs_ : apply_memory_)[op].push_back({attr, v.value});
          if (to_output && !first_output_.count(attr)) first_output_[attr] = v.value.value;  // in file order
          if (to_output) output_attr(attr);
        } else {
          throw Untranslated{at.loc, "a value that is neither a constant nor an attribute of the operator"};
        }
        if (to_state) state_attr(attr).memory = true;
      }
    }
  }
}

// Elaborations the exporter writes: `^norm*match NAME` (the matches of an
// operator with several), `^ATTR*plus*K (+ <v> K)` (an offset's shifted
// value) and a memory attribute's initial value (until `^ATTR*set`).
void Importer::collect_elaboration(Rule& r) {
  if (r.sp->actions.size() != 1 || r.sp->actions[0].is_call || r.sp->actions[0].attrs.size() != 1) return;
  const Action& a = r.sp->actions[0];
  const Action::Attr& at = a.attrs[0];
  if (at.values.size() != 1 || at.path.size() != 1) return;
  const std::string& attr = at.path[0].text;
  const RhsValue& v = at.values[0].value;
  if (attr == "norm*match" && !v.is_call && v.value.kind == Sym::Kind::Symbol) {
    matches_[v.value.text].push_back(&r);
    r.consumed = true;
    return;
  }
  std::size_t star = attr.find("*plus*") != std::string::npos ? attr.find("*plus*") : attr.find("*minus*");
  if (star != std::string::npos && v.is_call && (v.function == "+" || v.function == "-") && v.args.size() == 2 &&
      v.args[1].value.is_number()) {
    double k = v.args[1].value.number * (v.function == "-" ? -1 : 1);
    shift_attrs_[attr] = {attr.substr(0, star), k};
    r.consumed = true;
    return;
  }
  bool initial = false;
  for (const NCond& c : r.lhs)
    for (const Triple& t : c.triples)
      if (t.id == r.state && t.absent && t.attr == attr + "*set") initial = true;
  if (initial && !v.is_call && v.value.kind != Sym::Kind::Var) {
    initial_[attr] = v.value;
    state_attr(attr).memory = true;
    r.consumed = true;
  }
}

}  // namespace norm::soar
