// Proposals, comparison rules and elaborations as norm operators, `prefer`
// lines and rules; then the norm file.
#include <fmt/format.h>

#include <algorithm>

#include "compiler/soar/import_model.h"

namespace norm::soar {
namespace {

std::string name_of(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '-';
  while (out.find("--") != std::string::npos) out.replace(out.find("--"), 2, "-");
  while (!out.empty() && out.back() == '-') out.pop_back();
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "p-" + out;
  return out;
}

bool state_action(const Action& a, const Rule& r) { return !a.is_call && a.id.text == r.state; }

}  // namespace

std::string Importer::rhs_value(const RhsValue& v, const AttrInfo& a) const {
  if (v.is_call) throw Untranslated{v.loc, fmt::format("the right-hand function `({} ...)`", v.function)};
  if (v.value.kind == Sym::Kind::Var) return var(v.value.text);
  return value(v.value, a);
}

std::string Importer::unique_name(const std::string& base) {
  std::string n = name_of(base);
  if (norm_keyword(n)) n += "-1";
  std::string b = n;
  for (int k = 2; names_.count(n); ++k) n = fmt::format("{}-{}", b, k);
  names_.insert(n);
  return n;
}

void Importer::propose(Rule& r) {
  const Production& sp = *r.sp;
  std::string o;
  for (const Action& a : sp.actions)
    if (state_action(a, r))
      for (const Action::Attr& at : a.attrs)
        for (const RhsPref& v : at.values)
          if (at.path[0].text == "operator" && !v.value.is_call && v.value.value.kind == Sym::Kind::Var)
            o = v.value.value.text;
  std::string name;
  std::vector<std::pair<std::string, RhsValue>> params;
  std::vector<const RhsPref*> own;  // `(<s> ^operator <o> + =)`: the proposal's own preferences
  for (const Action& a : sp.actions)
    if (state_action(a, r))
      for (const Action::Attr& at : a.attrs)
        for (const RhsPref& v : at.values)
          if (at.path[0].text == "operator" && !v.pref.empty() && v.pref != "+") own.push_back(&v);
  for (const Action& a : sp.actions) {
    if (a.is_call || (a.id.text != o && !state_action(a, r))) {
      skip(Untranslated{a.loc, "a write beside the proposal (only the operator and its attributes are read)"}, sp);
      continue;
    }
    if (a.id.text != o) continue;
    for (const Action::Attr& at : a.attrs)
      for (const RhsPref& v : at.values) {
        if (at.path[0].text != "name") params.push_back({at.path[0].text, v.value});
        else if (!v.value.is_call && v.value.value.kind == Sym::Kind::Symbol) name = v.value.value.text;
      }
  }
  if (name.empty()) throw Untranslated{sp.loc, "the proposal gives its operator no constant `^name`"};
  OperatorOut op;
  op.soar_name = name;
  op.doc = sp.doc;
  op.loc = sp.name_loc;
  // The exporter's idiom: one proposal tests the flag the matches elaborate.
  const Rule* source = &r;
  for (const NCond& c : r.lhs)
    for (const Triple& t : c.triples)
      if (t.attr == "norm*match") {
        auto it = matches_.find(name);
        if (it == matches_.end() || it->second.size() != 1)
          throw Untranslated{t.loc, fmt::format("`^norm*match {}` without the one elaboration that makes it", name)};
        source = it->second[0];
      }
  op.conditions = lhs(*source);
  for (const auto& [attr, v] : params) {
    if (param_output_.count(attr))
      op.outputs.push_back({param_output_[attr], rhs_value(v, outputs_[param_output_[attr]])});
    else if (param_memory_.count(attr))
      op.memory.push_back({param_memory_[attr], rhs_value(v, state_[param_memory_[attr]])});
  }
  for (const auto& [attr, v] : apply_outputs_[name]) op.outputs.push_back({attr, rhs_value(v, outputs_[attr])});
  for (const auto& [attr, v] : apply_memory_[name]) op.memory.push_back({attr, rhs_value(v, state_[attr])});
  ++translated_;
  if (name == "norm*none") {
    fallback_ = op;
    return;
  }
  std::vector<std::string>& al = aliases_[name];
  op.name = unique_name(al.empty() ? name : fmt::format("{}-{}", name, al.size() + 1));
  if (!al.empty())
    diags_.report(Severity::Note, "soar-alias", sp.name_loc,
                  fmt::format("a second proposal of `{}` is the operator `{}`: in Soar both are candidates, as in "
                              "norm, and `{}`'s preferences are repeated for it",
                              name, op.name, name));
  al.push_back(op.name);
  static const std::map<std::string, std::string> unary = {
      {">", "best"}, {"<", "worst"}, {"!", "!"}, {"~", "~"}, {"-", "reject"}, {"=", "= 0"}};
  for (const RhsPref* v : own) {
    if (v->numeric) prefers_.push_back({fmt::format("prefer {} = {}", op.name, v->referent.value.text), sp.name_loc});
    else if (!v->binary && unary.count(v->pref))
      prefers_.push_back({fmt::format("prefer {} {}", op.name, unary.at(v->pref)), sp.name_loc});
    else skip(Untranslated{v->value.loc, fmt::format("the proposal's own preference `{}`", v->pref)}, sp);
  }
  operators_.push_back(std::move(op));
}

// The norm names a comparison's operator test stands for; false for the
// exporter's generic comparisons (instances, the on-none fallback).
bool Importer::candidate_names(const Triple& t, std::vector<std::string>& out) {
  for (const ValueTest& v : t.values) {
    const Test& x = v.test;
    std::vector<Sym> syms;
    if (x.kind == Test::Kind::Plain && x.operand.kind == Sym::Kind::Symbol) syms = {x.operand};
    else if (x.kind == Test::Kind::Disjunction) syms = x.disjuncts;
    else if (x.kind == Test::Kind::Plain && x.operand.kind == Sym::Kind::Var) return false;
    else if (x.kind == Test::Kind::Relation && x.rel == "<>" && x.operand.text == "norm*none") return false;
    else throw Untranslated{x.loc, "an operator test other than its name (a constant or `<< >>`)"};
    for (const Sym& s : syms) {
      if (s.text == "norm*none") return false;
      auto it = aliases_.find(s.text);
      if (it == aliases_.end())
        throw Untranslated{s.loc, fmt::format("`{}` is compared here, but no proposal proposes it", s.text)};
      out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
  return true;
}

void Importer::compare(Rule& r) {
  const Production& sp = *r.sp;
  std::map<std::string, std::vector<std::string>> names;
  std::set<const Triple*> used;
  for (const NCond& c : r.lhs)
    for (const Triple& t : c.triples) {
      auto role = r.roles.find(t.id);
      if (role == r.roles.end()) continue;
      if (role->second.kind == Role::Kind::State && t.attr == "operator") used.insert(&t);
      if (role->second.kind != Role::Kind::Candidate) continue;
      if (c.kind != Condition::Kind::Positive || t.attr != "name")
        throw Untranslated{t.loc, "a comparison that tests an operator's attributes (norm compares operators by name)"};
      used.insert(&t);
      if (!candidate_names(t, names[t.id])) {
        ++translated_;  // the exporter's own: implied by norm's decision
        return;
      }
    }
  std::string when = lhs(r, used);
  when = when == "  (state)\n" ? "" : " when\n" + when;
  auto named = [&](const RhsValue& v) -> const std::vector<std::string>& {
    if (v.is_call || v.value.kind != Sym::Kind::Var || !names.count(v.value.text))
      throw Untranslated{v.loc, "a preference for an operator this comparison does not name"};
    return names[v.value.text];
  };
  std::vector<std::string> lines;
  for (const Action& a : sp.actions) {
    if (!state_action(a, r)) throw Untranslated{a.loc, "a comparison that writes more than preferences"};
    for (const Action::Attr& at : a.attrs)
      for (const RhsPref& v : at.values) {
        if (at.path[0].text != "operator") throw Untranslated{at.loc, "a comparison that writes more than preferences"};
        const std::vector<std::string>& left = named(v.value);
        for (const std::string& x : left) {
          if (v.binary) {
            for (const std::string& y : named(v.referent))
              if (x != y) lines.push_back(fmt::format("prefer {} {} {}", x, v.pref == "&" ? "=" : v.pref, y));
            if (v.pref == "&") throw Untranslated{at.loc, "the parallel preference `&`"};
            continue;
          }
          static const std::map<std::string, std::string> unary = {
              {">", "best"}, {"<", "worst"}, {"!", "!"}, {"~", "~"}, {"-", "reject"}, {"=", "= 0"}};
          if (v.numeric) lines.push_back(fmt::format("prefer {} = {}", x, v.referent.value.text));
          else if (unary.count(v.pref)) lines.push_back(fmt::format("prefer {} {}", x, unary.at(v.pref)));
          else throw Untranslated{at.loc, fmt::format("the preference `{}` in a comparison rule", v.pref)};
        }
      }
  }
  for (const std::string& l : lines) prefers_.push_back({l + when, sp.name_loc});
  ++translated_;
}

void Importer::elaborate(Rule& r) {
  const Production& sp = *r.sp;
  std::string writes;
  for (const Action& a : sp.actions) {
    if (!state_action(a, r))
      throw Untranslated{a.loc, "an elaboration that writes other than the state (norm derives state attributes)"};
    for (const Action::Attr& at : a.attrs)
      for (const RhsPref& v : at.values) {
        const std::string& attr = at.path[0].text;
        if (at.path.size() != 1 || !(v.pref.empty() || v.pref == "+") || attr.find('*') != std::string::npos)
          throw Untranslated{at.loc, "a write other than `^attr value` to the state"};
        writes += fmt::format(" ^{} {}", attr, rhs_value(v.value, state_[attr]));
      }
  }
  // `elaborate*far` is the rule `far`: the prefix is Soar's naming convention.
  std::string base = sp.name;
  for (const char* prefix : {"elaborate*", "elaboration*", "elab*"})
    if (base.rfind(prefix, 0) == 0 && base.size() > std::string(prefix).size()) base = base.substr(std::string(prefix).size());
  std::string name = unique_name(base);
  std::string text = "rule " + name + (sp.doc.empty() ? "" : " " + quoted(sp.doc)) + "\n" + lhs(r) +
                     "--> (state" + writes + ")\n";
  rules_out_.push_back({name, text, sp.name_loc});
  ++translated_;
}

std::string Importer::emit(Imported& out) {
  std::string s = fmt::format("norm {} \"Imported from Soar by `norm import soar`.\"\n\n", opts_.name);
  s += declarations();
  auto settings = [](const OperatorOut& op) {
    std::string t;
    if (!op.outputs.empty()) {
      t += " (";
      for (std::size_t i = 0; i < op.outputs.size(); ++i)
        t += fmt::format("{}^{} {}", i ? " " : "", op.outputs[i].first, op.outputs[i].second);
      t += ")";
    }
    if (!op.memory.empty()) {
      t += " (state";
      for (const auto& [a, v] : op.memory) t += fmt::format(" ^{} {}", a, v);
      t += ")";
    }
    return t;
  };
  auto where = [&](Loc loc) { return fmt::format("# {}:{}\n", sm_.path(loc.file), loc.line); };
  if (fallback_) {
    std::string b;
    for (const auto& [a, v] : fallback_->outputs) b += fmt::format(" ^{} {}", a, v);
    s += where(fallback_->loc) + "behavior on-none \"what `norm*none` sets\" {" + b + " }\n\n";
  }
  for (const OperatorOut& op : operators_) {
    s += where(op.loc) + "operator " + op.name + (op.doc.empty() ? "" : " " + quoted(op.doc)) + "\n" +
         op.conditions + "-->" + settings(op) + "\n\n";
    out.production_locs[op.name] = op.loc;
  }
  for (const RuleOut& r : rules_out_) {
    s += where(r.loc) + r.text + "\n";
    out.production_locs[r.name] = r.loc;
  }
  for (const auto& [text, loc] : prefers_) {
    s += where(loc) + text + (text.back() == '\n' ? "" : "\n");
    out.preference_locs.push_back(loc);
  }
  if (fallback_) s += "\non none on-none\n";
  return s.back() == '\n' ? s : s + "\n";
}

}  // namespace norm::soar
