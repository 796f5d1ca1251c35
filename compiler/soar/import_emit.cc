// Writing norm text: values with their units, conditions from triples, and
// the operators, rules and preferences of the imported agent.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compiler/sema/units.h"
#include "compiler/soar/import_model.h"

namespace norm::soar {
namespace {

std::string number(double v, Dim dim) {
  const char* u = si_unit(dim);
  return *u ? fmt::format("{} {}", v, u) : fmt::format("{}", v);
}

std::string base_var(const std::string& v) { return v.substr(0, v.size() - 1) + "-base>"; }

}  // namespace

std::string Importer::value(const Sym& s, const AttrInfo& a) const {
  switch (a.kind) {
    case TypeKind::Bool:
      if (s.kind == Sym::Kind::Symbol && (s.text == "true" || s.text == "false")) return s.text;
      throw Untranslated{s.loc, fmt::format("`{}` where `true` or `false` is read", s.text)};
    case TypeKind::Enum:
      if (s.kind != Sym::Kind::Symbol || !plain_name(s.text) || norm_keyword(s.text))
        throw Untranslated{s.loc, fmt::format("`{}` cannot be a norm enum value", s.text)};
      if (a.from_schema && std::find(a.enum_values.begin(), a.enum_values.end(), s.text) == a.enum_values.end())
        throw Untranslated{s.loc, fmt::format("`{}` is not a value of the schema's enum `{}`", s.text, a.enum_name)};
      return s.text;
    case TypeKind::Int:
      if (s.is_number() && std::floor(s.number) == s.number) return fmt::format("{}", static_cast<long long>(s.number));
      throw Untranslated{s.loc, fmt::format("`{}` where an integer is read", s.text)};
    case TypeKind::Real:
      if (s.is_number()) return number(s.number, a.dim);
      throw Untranslated{s.loc, fmt::format("`{}` where a number is read", s.text)};
    case TypeKind::String:
      if (s.kind == Sym::Kind::String || s.kind == Sym::Kind::Symbol) return quoted(s.text);
      throw Untranslated{s.loc, fmt::format("`{}` where a string is read", s.text)};
    case TypeKind::Object: break;
  }
  throw Untranslated{s.loc, "an identifier where a value is read"};
}

std::string Importer::var(const std::string& v) const {
  if (v.size() > 1 && v[0] == '#') return "<path-" + v.substr(1) + ">";
  std::string out;
  for (char c : v) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '-';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "v" + out;
  return "<" + out + ">";
}

std::string Importer::test(const Test& t, const AttrInfo& a) const {
  auto operand = [&](const Sym& s) {
    if (s.kind != Sym::Kind::Var) return value(s, a);
    if (shifted_ && shifted_->count(s.text)) return shifted_->at(s.text);
    return var(s.text);
  };
  switch (t.kind) {
    case Test::Kind::Plain: return operand(t.operand);
    case Test::Kind::Relation: return t.rel + " " + operand(t.operand);
    case Test::Kind::Disjunction: {
      std::string s = "<<";
      for (const Sym& d : t.disjuncts) s += " " + value(d, a);
      return s + " >>";
    }
    case Test::Kind::Conjunction: {
      std::string s = "{";
      for (const Test& k : t.conjuncts) s += " " + test(k, a);
      return s + " }";
    }
  }
  return "";
}

std::string Importer::triple_tests(const Triple& t, const AttrInfo& a) const {
  if (t.values.empty()) return "<any-" + std::to_string(t.loc.line) + "-" + std::to_string(t.loc.col) + ">";
  if (t.values.size() == 1) return test(t.values[0].test, a);
  std::string s = "{";
  for (const ValueTest& v : t.values) s += " " + test(v.test, a);
  return s + " }";
}

const AttrInfo& Importer::info(const Role& role, const std::string& attr, Loc loc) {
  static const AttrInfo time = [] {
    AttrInfo a;
    a.kind = TypeKind::Real;
    a.dim = Dim::Time;
    a.from_schema = true;
    return a;
  }();
  static const AttrInfo cycle = [] {
    AttrInfo a;
    a.kind = TypeKind::Int;
    a.from_schema = true;
    return a;
  }();
  if (role.kind == Role::Kind::InputLink) return attr == "time" ? time : cycle;
  if (role.kind == Role::Kind::State && attr == "previous-since") return time;
  if (role.kind == Role::Kind::State && attr == "previous") {
    static const AttrInfo prev = [] {
      AttrInfo a;
      a.kind = TypeKind::Enum;
      return a;
    }();
    return prev;
  }
  AttrInfo* a = attr_at(role, attr, loc);
  if (!a) throw Untranslated{loc, fmt::format("`^{}` is not read as a condition", attr)};
  return *a;
}

// One Soar condition's triples as norm patterns: (norm id, " ^attr test")
// pieces, and whole negated patterns for `-^attr`.
void Importer::pieces(const NCond& c, const std::map<std::string, Role>& roles,
                      std::vector<std::pair<std::string, std::string>>& out, std::vector<std::string>& absent) {
  using K = Role::Kind;
  for (const Triple& t : c.triples) {
    if (skip_ && skip_->count(&t)) continue;
    auto it = roles.find(t.id);
    if (it == roles.end())
      throw Untranslated{t.loc, fmt::format("`{}` is not reached from the state or the input-link", var(t.id))};
    const Role& role = it->second;
    if (role.kind == K::Io || (role.kind == K::State && (t.attr == "io" || t.attr == "superstate" || t.attr == "type")))
      continue;
    if (role.kind == K::Candidate || role.kind == K::Selected || (role.kind == K::State && t.attr == "operator"))
      throw Untranslated{t.loc, "a test of the operator outside a comparison or apply rule"};
    if (role.kind == K::OutputLink) throw Untranslated{t.loc, "a test of the output-link"};
    std::string id = role.kind == K::Object ? var(t.id) : "state";
    std::string attr = t.attr;
    if (shift_attrs_.count(attr)) attr = shift_attrs_.at(attr).first;  // the base, bound by this test
    bool object_link = t.values.size() == 1 && t.values[0].test.kind == Test::Kind::Plain &&
                       t.values[0].test.operand.kind == Sym::Kind::Var && roles.count(t.values[0].test.operand.text) &&
                       roles.at(t.values[0].test.operand.text).kind == K::Object;
    if (role.kind == K::InputLink && attr != "time" && attr != "cycle" && !object_link && !t.absent) {
      // A value on the input-link itself: an attribute of the input `input-link`.
      const AttrInfo& a = info(Role{K::Object, "input-link"}, attr, t.loc);
      out.push_back({"state", fmt::format(" ^input-link.{} {}", attr, triple_tests(t, a))});
      continue;
    }
    if (role.kind == K::InputLink && attr != "time" && attr != "cycle") {
      if (t.absent) {
        absent.push_back(fmt::format("-(state ^{} <none-{}>)", attr, fresh_++));
        continue;
      }
      if (t.values.size() != 1 || t.values[0].test.kind != Test::Kind::Plain ||
          t.values[0].test.operand.kind != Sym::Kind::Var)
        throw Untranslated{t.loc, fmt::format("`^{}` on the input-link is not an identifier", attr)};
      out.push_back({"state", fmt::format(" ^{} {}", attr, var(t.values[0].test.operand.text))});
      continue;
    }
    const AttrInfo& a = info(role, attr, t.loc);
    if (t.absent) {
      absent.push_back(fmt::format("-({} ^{} <none-{}>)", id, attr, fresh_++));
      continue;
    }
    // A shifted value whose base this production does not bind: bind it.
    if (shift_attrs_.count(t.attr) && (t.values.size() != 1 || t.values[0].test.kind != Test::Kind::Plain ||
                                       t.values[0].test.operand.kind != Sym::Kind::Var))
      throw Untranslated{t.loc, fmt::format("`^{}` (a shifted value) tested other than by a variable", t.attr)};
    std::string tests = shift_attrs_.count(t.attr) ? base_var(var(t.values[0].test.operand.text))
                                                   : triple_tests(t, a);
    out.push_back({id, fmt::format(" ^{} {}", attr, tests)});
  }
  collapse_paths(out);
}

// A Soar path (`^environment.topology open`) is read as triples through an
// identifier of its own; it is written back as norm's dotted path.
void Importer::collapse_paths(std::vector<std::pair<std::string, std::string>>& ps) {
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < ps.size() && !changed; ++i) {
      std::size_t space = ps[i].second.rfind(' ');
      std::string value = ps[i].second.substr(space + 1);
      if (value.rfind("<path-", 0) != 0) continue;
      std::vector<std::size_t> children;
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (ps[j].first == value) children.push_back(j);
      bool used_elsewhere = false;
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (j != i && ps[j].first != value && ps[j].second.find(value) != std::string::npos) used_elsewhere = true;
      if (children.size() != 1 || used_elsewhere) continue;
      ps[i].second = ps[i].second.substr(0, space) + "." + ps[children[0]].second.substr(2);
      ps.erase(ps.begin() + static_cast<std::ptrdiff_t>(children[0]));
      changed = true;
    }
  }
}

std::string Importer::conditions(const std::vector<NCond>& cs, std::map<std::string, Role> roles) {
  std::string s;
  auto extend = [&](const NCond& c) {
    for (const Triple& t : c.triples)
      for (const ValueTest& v : t.values)
        if (roles.count(t.id) && v.test.kind == Test::Kind::Plain && v.test.operand.kind == Sym::Kind::Var)
          if (auto role = child_role(roles.at(t.id), t.attr, v.acceptable, ids_->count(v.test.operand.text) > 0);
              role && !roles.count(v.test.operand.text))
            roles[v.test.operand.text] = *role;
  };
  for (const NCond& c : cs) {
    if (c.kind == Condition::Kind::Conjunction) {
      std::map<std::string, Role> local = roles;
      std::vector<NCond> inner = c.conj;
      for (const NCond& k : inner)
        if (k.kind == Condition::Kind::Positive)
          for (const Triple& t : k.triples)
            for (const ValueTest& v : t.values)
              if (local.count(t.id) && v.test.kind == Test::Kind::Plain && v.test.operand.kind == Sym::Kind::Var)
                if (auto role = child_role(local.at(t.id), t.attr, v.acceptable, ids_->count(v.test.operand.text) > 0); role)
                  local.emplace(v.test.operand.text, *role);
      std::string body = conditions(inner, local);
      if (!body.empty()) s += "  -{\n" + body + "  }\n";
      continue;
    }
    std::map<std::string, Role> saved = roles;
    if (c.kind == Condition::Kind::Negative) extend(c);
    std::vector<std::pair<std::string, std::string>> ps;
    std::vector<std::string> absent;
    pieces(c, roles, ps, absent);
    // One pattern per identifier, in the order they first appear.
    std::vector<std::string> ids, patterns;
    for (const auto& [id, piece] : ps)
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    for (const std::string& id : ids) {
      std::string p = "(" + id;
      for (const auto& [pid, piece] : ps)
        if (pid == id) p += piece;
      patterns.push_back(p + ")");
    }
    if (c.kind == Condition::Kind::Negative) {
      roles = saved;
      if (!absent.empty()) throw Untranslated{c.loc, "`-^attr` inside a negation"};
      if (patterns.size() == 1) s += "  -" + patterns[0] + "\n";
      else if (!patterns.empty()) {
        s += "  -{";
        for (const std::string& p : patterns) s += " " + p;
        s += " }\n";
      }
      continue;
    }
    for (const std::string& p : patterns) s += "  " + p + "\n";
    for (const std::string& a : absent) s += "  " + a + "\n";
  }
  return s;
}

// A production's conditions; offsets read through the exporter's shifted
// values become `<v> + K` on the base value.
std::string Importer::lhs(const Rule& r, const std::set<const Triple*>& extra) {
  std::set<const Triple*> skipped = extra;
  std::map<std::string, std::string> shifted;
  // Every triple of the rule, at every depth: the exporter keeps a shifted
  // value beside its base, in the same negation or outside any.
  std::vector<const Triple*> all = all_triples(r);
  auto plain = [](const Triple& t) {
    return t.values.size() == 1 && t.values[0].test.kind == Test::Kind::Plain &&
           t.values[0].test.operand.kind == Sym::Kind::Var;
  };
  for (const Triple* t : all) {
    auto it = shift_attrs_.find(t->attr);
    if (it == shift_attrs_.end() || !plain(*t)) continue;
    const std::string w = t->values[0].test.operand.text;
    std::string base = base_var(var(w));
    for (const Triple* b : all)
      if (b->id == t->id && b->attr == it->second.first && plain(*b)) {
        base = var(b->values[0].test.operand.text);
        skipped.insert(t);
      }
    auto role = r.roles.find(t->id);
    Role rl = role != r.roles.end() ? role->second : Role{Role::Kind::State, ""};
    const AttrInfo& a = info(rl, it->second.first, t->loc);
    double k = it->second.second;
    std::string amount = a.kind == TypeKind::Int ? fmt::format("{}", static_cast<long long>(std::fabs(k)))
                                                 : number(std::fabs(k), a.dim);
    shifted[w] = fmt::format("{} {} {}", base, k < 0 ? "-" : "+", amount);
  }
  skip_ = &skipped;
  shifted_ = &shifted;
  ids_ = &r.ids;
  std::string s;
  try {
    s = conditions(r.lhs, r.roles);
  } catch (...) {
    skip_ = nullptr;
    ids_ = nullptr;
    shifted_ = nullptr;
    throw;
  }
  skip_ = nullptr;
  ids_ = nullptr;
  shifted_ = nullptr;
  return s.empty() ? "  (state)\n" : s;
}

}  // namespace norm::soar
