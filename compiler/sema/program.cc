#include "compiler/sema/program.h"

#include <cmath>

#include <fmt/format.h>

namespace norm {

Index ObjectType::find(std::string_view attr) const {
  for (std::size_t i = 0; i < attrs.size(); ++i)
    if (attrs[i].name == attr) return static_cast<Index>(i);
  return kNone;
}

const char* rel_text(Rel r) {
  switch (r) {
    case Rel::Eq: return "=";
    case Rel::Ne: return "<>";
    case Rel::Lt: return "<";
    case Rel::Le: return "<=";
    case Rel::Gt: return ">";
    case Rel::Ge: return ">=";
    case Rel::SameType: return "<=>";
  }
  return "=";
}

const char* preference_kind_text(Preference::Kind k) {
  switch (k) {
    case Preference::Kind::Better: return ">";
    case Preference::Kind::Indifferent: return "=";
    case Preference::Kind::NumericIndifferent: return "= (numeric)";
    case Preference::Kind::Best: return "best";
    case Preference::Kind::Worst: return "worst";
    case Preference::Kind::Reject: return "reject";
    case Preference::Kind::Require: return "require";
    case Preference::Kind::Prohibit: return "prohibit";
  }
  return "?";
}

Index Program::find_production(std::string_view name, Production::Kind kind) const {
  for (std::size_t i = 0; i < productions.size(); ++i)
    if (productions[i].kind == kind && productions[i].name == name) return static_cast<Index>(i);
  return kNone;
}

Index Program::find_output(std::string_view name) const {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i].name == name) return static_cast<Index>(i);
  return kNone;
}

std::vector<Index> Program::operators() const {
  std::vector<Index> out;
  for (std::size_t i = 0; i < productions.size(); ++i)
    if (productions[i].kind == Production::Kind::Operator) out.push_back(static_cast<Index>(i));
  return out;
}

std::string Program::format(const Value& v) const {
  switch (v.kind) {
    case TypeKind::Bool: return v.integer ? "true" : "false";
    case TypeKind::Int: return fmt::format("{}", v.integer);
    case TypeKind::Real: {
      const char* u = si_unit(v.dim);
      return *u ? fmt::format("{:g} {}", v.real, u) : fmt::format("{:g}", v.real);
    }
    case TypeKind::Enum:
      if (v.enum_id < enums.size() && v.integer >= 0 &&
          static_cast<std::size_t>(v.integer) < enums[v.enum_id].values.size())
        return enums[v.enum_id].values[static_cast<std::size_t>(v.integer)];
      return "?";
    case TypeKind::String: return fmt::format("\"{}\"", v.text);
    case TypeKind::Object: return "<object>";
  }
  return "?";
}

std::string Program::format_offset(const Type& t, double offset) const {
  if (offset == 0) return "";
  Value v;
  v.kind = t.kind == TypeKind::Int ? TypeKind::Int : TypeKind::Real;
  v.dim = t.dim;
  v.real = std::fabs(offset);
  v.integer = static_cast<std::int64_t>(std::fabs(offset));
  return fmt::format(" {} {}", offset < 0 ? "-" : "+", format(v));
}

std::string Program::format(const Type& t) const {
  switch (t.kind) {
    case TypeKind::Bool: return "bool";
    case TypeKind::Int: return "int";
    case TypeKind::Real: return dim_name(t.dim);
    case TypeKind::Enum: return t.id < enums.size() ? enums[t.id].name : "enum";
    case TypeKind::String: return "string";
    case TypeKind::Object: return t.id < types.size() ? types[t.id].name : "object";
  }
  return "?";
}

}  // namespace norm
