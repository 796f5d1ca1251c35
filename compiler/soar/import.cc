#include "compiler/soar/import.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "compiler/sema/units.h"
#include "compiler/soar/import_model.h"

namespace norm::soar {
namespace {

// ---- normalizing conditions into (id ^attr tests) triples ----

Untranslated untranslated(Loc loc, std::string why) { return Untranslated{loc, std::move(why)}; }

void add_attr(const std::string& id, const AttrTest& a, std::vector<Triple>& out, int& fresh) {
  for (const Sym& s : a.path)
    if (s.kind != Sym::Kind::Symbol) throw untranslated(s.loc, "an attribute that is not a symbol");
  if (a.negated) {
    if (a.path.size() != 1 || !a.values.empty())
      throw untranslated(a.loc, "a negated attribute test other than `-^attr`");
    out.push_back(Triple{id, a.path[0].text, {}, true, a.loc});
    return;
  }
  std::string cur = id;
  for (std::size_t i = 0; i + 1 < a.path.size(); ++i) {
    std::string next = fmt::format("#{}", fresh++);
    ValueTest v;
    v.test.operand.kind = Sym::Kind::Var;
    v.test.operand.text = next;
    v.test.loc = a.path[i].loc;
    out.push_back(Triple{cur, a.path[i].text, {v}, false, a.path[i].loc});
    cur = next;
  }
  out.push_back(Triple{cur, a.path.back().text, a.values, false, a.loc});
}

NCond normalize(const Condition& c, int& fresh) {
  NCond n;
  n.kind = c.kind;
  n.loc = c.loc;
  if (c.kind == Condition::Kind::Conjunction) {
    for (const Condition& k : c.conjunction) n.conj.push_back(normalize(k, fresh));
    return n;
  }
  if (c.id.kind != Test::Kind::Plain || c.id.operand.kind != Sym::Kind::Var)
    throw untranslated(c.id.loc, "an identifier test that is not a variable");
  n.state = c.state;
  n.id = c.id.operand.text;
  for (const AttrTest& a : c.attrs) add_attr(c.id.operand.text, a, n.triples, fresh);
  return n;
}

std::optional<std::string> plain_var(const ValueTest& v) {
  if (v.test.kind == Test::Kind::Plain && v.test.operand.kind == Sym::Kind::Var) return v.test.operand.text;
  return std::nullopt;
}

// The roles of a production's variables, from its positive conditions.
void find_roles(Rule& r) {
  for (const NCond& c : r.lhs)
    if (c.kind == Condition::Kind::Positive && c.state && r.state.empty()) r.state = c.id;
  if (r.state.empty()) throw untranslated(r.sp->loc, "no `(state <s> ...)` condition");
  r.roles[r.state] = Role{Role::Kind::State, ""};
  for (bool changed = true; changed;) {
    changed = false;
    for (const NCond& c : r.lhs) {
      if (c.kind != Condition::Kind::Positive) continue;
      for (const Triple& t : c.triples) {
        auto it = r.roles.find(t.id);
        if (it == r.roles.end()) continue;
        for (const ValueTest& v : t.values) {
          std::optional<std::string> var = plain_var(v);
          if (!var || r.roles.count(*var)) continue;
          std::optional<Role> role = child_role(it->second, t.attr, v.acceptable, r.ids.count(*var) > 0);
          if (!role) continue;
          r.roles[*var] = *role;
          changed = true;
        }
      }
    }
  }
}

}  // namespace

std::optional<Role> child_role(const Role& parent, const std::string& attr, bool acceptable, bool is_id) {
  using K = Role::Kind;
  switch (parent.kind) {
    case K::State:
      if (attr == "io") return Role{K::Io, ""};
      if (attr == "operator") return Role{acceptable ? K::Candidate : K::Selected, ""};
      return std::nullopt;
    case K::Io:
      if (attr == "input-link") return Role{K::InputLink, ""};
      if (attr == "output-link") return Role{K::OutputLink, ""};
      return std::nullopt;
    case K::InputLink:
      if (attr == "time" || attr == "cycle" || !is_id) return std::nullopt;
      return Role{K::Object, attr};
    default: return std::nullopt;
  }
}

bool norm_keyword(const std::string& s) {
  static const std::set<std::string> k = {"norm",  "import", "const", "enum",  "input",  "output", "derived",
                                          "memory", "behavior", "operator", "rule", "prefer", "tiers", "in",
                                          "on",    "when",   "state", "true",  "false",  "test",   "given",
                                          "expect", "impasse", "pragma"};
  return k.count(s) > 0;
}

bool plain_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::vector<const Triple*> all_triples(const Rule& r) {
  std::vector<const Triple*> out;
  std::vector<const NCond*> todo;
  for (const NCond& c : r.lhs) todo.push_back(&c);
  while (!todo.empty()) {
    const NCond* c = todo.back();
    todo.pop_back();
    for (const NCond& k : c->conj) todo.push_back(&k);
    for (const Triple& t : c->triples) out.push_back(&t);
  }
  return out;
}

Rule read_rule(const Production& sp, int& fresh) {
  Rule r;
  r.sp = &sp;
  for (const Condition& c : sp.conditions) r.lhs.push_back(normalize(c, fresh));
  for (const Triple* t : all_triples(r)) r.ids.insert(t->id);
  find_roles(r);
  for (const NCond& c : r.lhs)
    for (const Triple& t : c.triples)
      if (t.id == r.state && c.kind == Condition::Kind::Positive &&
          (t.attr == "impasse" || (t.attr == "superstate" && !t.values.empty() &&
                                   t.values[0].test.operand.kind == Sym::Kind::Var)))
        throw Untranslated{t.loc, "a substate rule (it tests `^" + t.attr + "`): norm decides in one state, "
                                  "with impasse policies where Soar opens a substate"};
  for (const auto& [var, role] : r.roles) {
    if (role.kind == Role::Kind::Selected) r.kind = Rule::Kind::Apply;
    if (role.kind == Role::Kind::Candidate && r.kind != Rule::Kind::Apply) r.kind = Rule::Kind::Compare;
  }
  if (r.kind == Rule::Kind::Elaborate)
    for (const Action& a : sp.actions)
      if (!a.is_call && a.id.kind == Sym::Kind::Var && a.id.text == r.state)
        for (const Action::Attr& at : a.attrs)
          if (at.path.size() == 1 && at.path[0].text == "operator")
            for (const RhsPref& v : at.values)
              if (v.pref.empty() || v.pref == "+") r.kind = Rule::Kind::Propose;
  return r;
}

void Importer::skip(const Untranslated& u, const Production& sp) {
  diags_.warning("soar-untranslated", u.loc.known() ? u.loc : sp.loc, fmt::format("left out of `{}`: {}", sp.name, u.why));
}

bool Importer::run(const std::vector<SoarFile>& files, Imported& out) {
  if (!load_schema()) return false;
  int fresh = 0;
  for (const SoarFile& f : files)
    for (const Production& sp : f.productions) {
      ++out.productions_read;
      try {
        rules_.push_back(read_rule(sp, fresh));
      } catch (const Untranslated& u) {
        skip(u, sp);
      }
    }
  // Every step may refuse a production; it is then left out of the rest.
  auto each = [&](auto&& step) {
    for (Rule& r : rules_) {
      if (r.dropped) continue;
      try {
        step(r);
      } catch (const Untranslated& u) {
        skip(u, *r.sp);
        r.consumed = true;
        r.dropped = true;
      }
    }
  };
  each([&](Rule& r) { collect(r); });
  for (const Rule& r : rules_)
    if (r.consumed && !r.dropped) ++translated_;
  each([&](Rule& r) { observe(r); });
  observe_writes();
  try {
    settle_types();
  } catch (const Untranslated& u) {
    diags_.warning("soar-untranslated", u.loc, fmt::format("a value left out of the schema: {}", u.why));
  }
  for (Rule::Kind kind : {Rule::Kind::Propose, Rule::Kind::Compare, Rule::Kind::Elaborate})
    each([&](Rule& r) {
      if (r.kind == kind && !r.consumed) {
        if (kind == Rule::Kind::Propose) propose(r);
        else if (kind == Rule::Kind::Compare) compare(r);
        else elaborate(r);
      }
    });
  out.productions_translated = translated_;
  if (operators_.empty()) {
    diags_.error("soar-no-operators", Loc{}, "no operator proposal could be read: nothing to check");
    return false;
  }
  out.text = emit(out);
  return true;
}

bool import_soar(const std::vector<SoarFile>& files, const ImportOptions& opts, SourceManager& sm, Imported& out,
                 DiagnosticBag& diags) {
  Importer im(opts, sm, diags);
  return im.run(files, out);
}

void relocate(Program& p, const Imported& imported) {
  for (norm::Production& pr : p.productions) {
    auto it = imported.production_locs.find(pr.name);
    if (it != imported.production_locs.end()) pr.loc = it->second;
  }
  if (p.preferences.size() == imported.preference_locs.size())
    for (std::size_t i = 0; i < p.preferences.size(); ++i) p.preferences[i].loc = imported.preference_locs[i];
}

}  // namespace norm::soar
