// Pass 2: the typed working-memory schema (the state, one object type per
// input, derived and memory attributes), the outputs, and the behaviors.
#include <fmt/format.h>

#include <algorithm>
#include <unordered_set>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

bool add_attr(Context& cx, ObjectType& t, Attribute a, const ast::Name& name) {
  if (Index i = t.find(a.name); i != kNone) {
    Diagnostic& d = cx.diags.error(
        "duplicate-attribute", name.loc,
        fmt::format("attribute ^{} of `{}` is declared twice", a.name, t.name));
    if (t.attrs[i].loc.known()) d.notes.push_back({t.attrs[i].loc, "first declared here"});
    else d.notes.push_back({Loc{}, fmt::format("^{} is built in", a.name)});
    return false;
  }
  t.attrs.push_back(std::move(a));
  return true;
}

const char* block_name(ast::Schema::Kind k) {
  switch (k) {
    case ast::Schema::Kind::Input: return "input";
    case ast::Schema::Kind::Derived: return "derived";
    case ast::Schema::Kind::Memory: return "memory";
    case ast::Schema::Kind::Output: return "output";
  }
  return "";
}

// Checks the modifiers and default of one attribute declaration.
void attr_modifiers(Context& cx, const ast::Schema& s, const ast::AttrDecl& d, Attribute& a) {
  for (const ast::Name& m : d.modifiers) {
    if (m.text == "unique" || m.text == "optional") {
      if (s.kind != ast::Schema::Kind::Input) {
        cx.diags.error("bad-modifier", m.loc,
                       fmt::format("`{}` applies to input attributes, not to {} attributes", m.text,
                                   block_name(s.kind)));
      } else if (m.text == "unique" && !(s.modifier && s.modifier->text == "multiple")) {
        Diagnostic& dg = cx.diags.error(
            "bad-modifier", m.loc,
            fmt::format("`unique` needs several objects, but input `{}` is single", s.name.text));
        dg.fixit = fmt::format("input {} multiple {{ ... }}", s.name.text);
      } else if (m.text == "unique") {
        a.unique = true;
      } else {
        a.optional = true;
      }
      continue;
    }
    cx.diags.error("unknown-modifier", m.loc,
                   fmt::format("unknown attribute modifier `{}`{}", m.text,
                               did_you_mean(m.text, {"unique", "optional"})));
  }
  if (d.default_value && s.kind != ast::Schema::Kind::Memory && s.kind != ast::Schema::Kind::Output)
    cx.diags.error("bad-modifier", d.default_value->loc,
                   fmt::format("{} attributes have no default value", block_name(s.kind)));
}

// ^previous, the operator applied on the last cycle that applied one (an
// enum `operator` of every operator's name, in declaration order), and
// ^previous-since, the ^time at which it began to be applied without a
// break. Both are absent until an operator is applied. They let a norm
// keep a mode (hysteresis) or hold it a while (a dwell time) without
// memory bookkeeping.
void add_previous(Context& cx, ObjectType& state) {
  Program& p = cx.program;
  EnumType ops{"operator", {}, Loc{}};
  std::unordered_set<std::string_view> seen;  // a duplicate is reported elsewhere; one value each
  cx.each<ast::Production>([&](const ast::Production& pr) {
    if (pr.kind == ast::Production::Kind::Operator && seen.insert(pr.name.text).second)
      ops.values.push_back(pr.name.text);
  });
  if (ops.values.empty()) return;
  Index id = static_cast<Index>(p.enums.size());
  p.enums.push_back(std::move(ops));
  Attribute prev{"previous", Type{TypeKind::Enum, Dim::Number, id}, AttrOrigin::Builtin, false, false,
                 std::nullopt, Loc{}};
  prev.optional = true;
  Attribute since{"previous-since", Type{TypeKind::Real, Dim::Time, kNone}, AttrOrigin::Builtin, false,
                  false, std::nullopt, Loc{}};
  since.optional = true;
  state.attrs.push_back(std::move(prev));
  state.attrs.push_back(std::move(since));
}

}  // namespace

void build_schema(Context& cx) {
  Program& p = cx.program;
  p.types.clear();
  ObjectType state{"state", {}, Loc{}};
  state.attrs.push_back({"time", Type{TypeKind::Real, Dim::Time, kNone}, AttrOrigin::Builtin, false,
                         false, std::nullopt, Loc{}});
  state.attrs.push_back({"cycle", Type{TypeKind::Int, Dim::Number, kNone}, AttrOrigin::Builtin,
                         false, false, std::nullopt, Loc{}});
  add_previous(cx, state);
  p.types.push_back(std::move(state));

  // Inputs first, so object type i is input i (as declare_names numbered them).
  cx.each<ast::Schema>([&](const ast::Schema& s) {
    if (s.kind != ast::Schema::Kind::Input) return;
    bool multiple = false;
    if (s.modifier) {
      if (s.modifier->text == "multiple") multiple = true;
      else
        cx.diags.error("unknown-modifier", s.modifier->loc,
                       fmt::format("unknown input modifier `{}`{}", s.modifier->text,
                                   did_you_mean(s.modifier->text, {"multiple"})));
    }
    auto it = cx.inputs.find(s.name.text);
    bool first = it != cx.inputs.end() && it->second.loc == s.name.loc;
    ObjectType t{s.name.text, {}, s.name.loc};
    for (const ast::AttrDecl& d : s.attrs) {
      std::optional<Type> ty = resolve_type(cx, d.type);
      Attribute a{d.attr.text, ty.value_or(Type{}), AttrOrigin::Input, false, false, std::nullopt,
                  d.attr.loc};
      attr_modifiers(cx, s, d, a);
      add_attr(cx, t, std::move(a), d.attr);
    }
    if (!first) return;  // a duplicate input: checked above, not added
    Index id = static_cast<Index>(p.types.size());
    p.types.push_back(std::move(t));
    Attribute link{s.name.text, Type{TypeKind::Object, Dim::Number, id}, AttrOrigin::Input, false,
                   multiple, std::nullopt, s.name.loc};
    add_attr(cx, p.types[kStateType], std::move(link), s.name);
  });

  cx.each<ast::Schema>([&](const ast::Schema& s) {
    if (s.kind == ast::Schema::Kind::Input) return;
    for (const ast::AttrDecl& d : s.attrs) {
      std::optional<Type> ty = resolve_type(cx, d.type);
      Attribute probe{d.attr.text, ty.value_or(Type{}), AttrOrigin::Derived, false, false,
                      std::nullopt, d.attr.loc};
      attr_modifiers(cx, s, d, probe);
      if (s.kind == ast::Schema::Kind::Output) {
        if (Index o = p.find_output(d.attr.text); o != kNone) {
          Diagnostic& dg = cx.diags.error("duplicate-attribute", d.attr.loc,
                                          fmt::format("output ^{} is declared twice", d.attr.text));
          dg.notes.push_back({p.outputs[o].loc, "first declared here"});
          continue;
        }
        Output out{d.attr.text, probe.type, Value{}, d.attr.loc};
        if (!d.default_value) {
          Diagnostic& dg = cx.diags.error(
              "missing-default", d.attr.loc,
              fmt::format("output ^{} needs a default value (used when no operator sets it)",
                          d.attr.text));
          dg.fixit = fmt::format("^{} {} = ...", d.attr.text, d.type.text);
        } else if (ty) {
          if (auto v = resolve_value(cx, *d.default_value, *ty, "output ^" + d.attr.text))
            out.default_value = *v;
        }
        p.outputs.push_back(std::move(out));
        continue;
      }
      probe.origin = s.kind == ast::Schema::Kind::Derived ? AttrOrigin::Derived : AttrOrigin::Memory;
      if (s.kind == ast::Schema::Kind::Memory && d.default_value && ty)
        probe.initial = resolve_value(cx, *d.default_value, *ty, "memory ^" + d.attr.text);
      add_attr(cx, p.types[kStateType], std::move(probe), d.attr);
    }
  });

  cx.each<ast::Behavior>([&](const ast::Behavior& b) {
    if (cx.behaviors.at(b.name.text).loc != b.name.loc) return;  // duplicate
    Behavior out{b.name.text, b.doc, {}, b.loc};
    std::vector<std::string> names;
    for (const Output& o : p.outputs) names.push_back(o.name);
    for (const ast::Setting& s : b.settings) {
      Index o = p.find_output(s.attr.text);
      if (o == kNone) {
        cx.diags.error("unknown-attribute", s.attr.loc,
                       fmt::format("behavior `{}` sets ^{}, which is not an output{}", b.name.text,
                                   s.attr.text, did_you_mean(s.attr.text, names)));
        continue;
      }
      for (const auto& [prev, v] : out.settings)
        if (prev == o)
          cx.diags.error("duplicate-attribute", s.attr.loc,
                         fmt::format("behavior `{}` sets ^{} twice", b.name.text, s.attr.text));
      if (auto v = resolve_value(cx, s.value, p.outputs[o].type, "output ^" + s.attr.text))
        out.settings.emplace_back(o, *v);
    }
    p.behaviors.push_back(std::move(out));
  });
}

}  // namespace norm::sema
