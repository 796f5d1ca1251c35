// Typing of written values and type names: units, enums, constants.
#include <fmt/format.h>

#include <cmath>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

std::string describe_written(const ast::Value& v) {
  switch (v.kind) {
    case ast::Value::Kind::Number:
      return v.number.unit.empty() ? fmt::format("`{}` is a number", v.number.number_text)
                                   : fmt::format("`{} {}` is a number", v.number.number_text,
                                                 v.number.unit);
    case ast::Value::Kind::Bool: return fmt::format("`{}` is a bool", v.boolean ? "true" : "false");
    case ast::Value::Kind::String: return fmt::format("\"{}\" is a string", v.text);
    case ast::Value::Kind::Symbol: return fmt::format("`{}` is a name", v.text);
  }
  return "the value";
}

}  // namespace

std::string describe_type(const Program& p, const Type& t) {
  switch (t.kind) {
    case TypeKind::Enum: return fmt::format("one of enum `{}`", p.format(t));
    case TypeKind::Object: return fmt::format("an object (`{}`)", p.format(t));
    case TypeKind::Int: return "an int";
    case TypeKind::Real:
      if (t.dim == Dim::Number) return "a number without unit";
      return fmt::format("a {} ({})", dim_name(t.dim), si_unit(t.dim));
    default: return fmt::format("a {}", p.format(t));
  }
}

namespace {

std::optional<Value> resolve_number(Context& cx, const ast::Value& v, const Type& t,
                                    const std::string& subject) {
  const ast::Quantity& q = v.number;
  if (t.kind == TypeKind::Int) {
    if (!q.is_integer || !q.unit.empty()) {
      cx.diags.error("type-mismatch", v.loc,
                     fmt::format("{}, but {} is an int", describe_written(v), subject));
      return std::nullopt;
    }
    Value out;
    out.kind = TypeKind::Int;
    if (std::fabs(q.number) > 9.0e15) {
      cx.diags.error("bad-number", v.loc, fmt::format("integer `{}` is out of range", q.number_text));
      return std::nullopt;
    }
    out.integer = static_cast<std::int64_t>(q.number);
    return out;
  }
  if (t.kind != TypeKind::Real) {
    cx.diags.error("type-mismatch", v.loc,
                   fmt::format("{}, but {} is {}", describe_written(v), subject,
                               describe_type(cx.program, t)));
    return std::nullopt;
  }
  Value out;
  out.kind = TypeKind::Real;
  out.dim = t.dim;
  if (q.unit.empty()) {
    if (t.dim != Dim::Number) {
      Diagnostic& d = cx.diags.error(
          "missing-unit", v.loc,
          fmt::format("`{}` needs a unit: {} is a {} ({})", q.number_text, subject, dim_name(t.dim),
                      si_unit(t.dim)));
      d.fixit = fmt::format("{} {}", q.number_text, si_unit(t.dim));
      return std::nullopt;
    }
    out.real = q.number;
    return out;
  }
  std::optional<Unit> u = parse_unit(q.unit);
  if (!u) {
    cx.diags.error("unknown-unit", q.unit_loc,
                   fmt::format("unknown unit `{}`{}", q.unit, did_you_mean(q.unit, unit_names())));
    return std::nullopt;
  }
  if (u->dim != t.dim) {
    cx.diags.error("unit-mismatch", v.loc,
                   fmt::format("`{} {}` is a {}, but {} is {}", q.number_text, q.unit,
                               dim_name(u->dim), subject, describe_type(cx.program, t)));
    return std::nullopt;
  }
  out.real = q.number * u->to_si;
  return out;
}

}  // namespace

std::optional<Value> resolve_value(Context& cx, const ast::Value& v, const Type& t,
                                   const std::string& subject) {
  switch (v.kind) {
    case ast::Value::Kind::Number: return resolve_number(cx, v, t, subject);
    case ast::Value::Kind::Bool:
      if (t.kind != TypeKind::Bool) break;
      {
        Value out;
        out.kind = TypeKind::Bool;
        out.integer = v.boolean ? 1 : 0;
        return out;
      }
    case ast::Value::Kind::String:
      if (t.kind != TypeKind::String) break;
      {
        Value out;
        out.kind = TypeKind::String;
        out.text = v.text;
        return out;
      }
    case ast::Value::Kind::Symbol: {
      if (t.kind == TypeKind::Enum) {
        const EnumType& e = cx.program.enums[t.id];
        for (std::size_t i = 0; i < e.values.size(); ++i)
          if (e.values[i] == v.text) {
            Value out;
            out.kind = TypeKind::Enum;
            out.enum_id = t.id;
            out.integer = static_cast<std::int64_t>(i);
            return out;
          }
      }
      // A constant stands for its value, typed at the place of use.
      if (auto it = cx.const_decls.find(v.text); it != cx.const_decls.end()) {
        const ast::Value& cv = it->second->value;
        if (cv.kind == ast::Value::Kind::Symbol && cv.text == v.text) break;  // const x = x
        ast::Value inner = cv;
        inner.loc = v.loc;
        return resolve_value(cx, inner, t, subject);
      }
      if (t.kind == TypeKind::Enum) {
        const EnumType& e = cx.program.enums[t.id];
        std::vector<std::string> cands = e.values;
        for (const auto& [name, c] : cx.const_decls) cands.push_back(name);
        Diagnostic& d = cx.diags.error(
            "unknown-value", v.loc,
            fmt::format("`{}` is not a value of enum `{}`{}", v.text, e.name, did_you_mean(v.text, cands)));
        d.notes.push_back({e.loc, fmt::format("enum `{}` is declared here", e.name)});
        return std::nullopt;
      }
      // Not an enum place: a value of some enum is a type error, else unknown.
      for (const EnumType& e : cx.program.enums)
        for (const std::string& val : e.values)
          if (val == v.text) {
            cx.diags.error("type-mismatch", v.loc,
                           fmt::format("`{}` is a value of enum `{}`, but {} is {}", v.text, e.name,
                                       subject, describe_type(cx.program, t)));
            return std::nullopt;
          }
      std::vector<std::string> cands;
      for (const auto& [name, c] : cx.const_decls) cands.push_back(name);
      cx.diags.error("unknown-constant", v.loc,
                     fmt::format("unknown constant `{}`{}", v.text, did_you_mean(v.text, cands)));
      return std::nullopt;
    }
  }
  cx.diags.error("type-mismatch", v.loc,
                 fmt::format("{}, but {} is {}", describe_written(v), subject,
                             describe_type(cx.program, t)));
  return std::nullopt;
}

std::optional<Type> resolve_type(Context& cx, const ast::Name& name) {
  if (name.text == "bool") return Type{TypeKind::Bool, Dim::Number, kNone};
  if (name.text == "int") return Type{TypeKind::Int, Dim::Number, kNone};
  if (name.text == "string") return Type{TypeKind::String, Dim::Number, kNone};
  if (auto d = dim_from_name(name.text)) return Type{TypeKind::Real, *d, kNone};
  if (auto it = cx.enums.find(name.text); it != cx.enums.end())
    return Type{TypeKind::Enum, Dim::Number, it->second.index};
  std::vector<std::string> cands = {"bool", "int", "string", "number", "length", "time",
                                    "speed", "acceleration", "angle", "frequency"};
  for (const auto& [n, e] : cx.enums) cands.push_back(n);
  cx.diags.error("unknown-type", name.loc,
                 fmt::format("unknown type `{}`{}", name.text, did_you_mean(name.text, cands)));
  return std::nullopt;
}

}  // namespace norm::sema
