#include "compiler/sema/units.h"

#include <numbers>

namespace norm {
namespace {

struct UnitEntry {
  const char* name;
  Unit unit;
};
constexpr UnitEntry kUnits[] = {
    {"m", {Dim::Length, 1.0}},          {"s", {Dim::Time, 1.0}},
    {"m/s", {Dim::Speed, 1.0}},         {"m/s^2", {Dim::Acceleration, 1.0}},
    {"rad", {Dim::Angle, 1.0}},         {"deg", {Dim::Angle, std::numbers::pi / 180.0}},
    {"Hz", {Dim::Frequency, 1.0}},
};

struct DimEntry {
  Dim dim;
  const char* name;
  const char* unit;
};
constexpr DimEntry kDims[] = {
    {Dim::Number, "number", ""},     {Dim::Length, "length", "m"},
    {Dim::Time, "time", "s"},        {Dim::Speed, "speed", "m/s"},
    {Dim::Acceleration, "acceleration", "m/s^2"}, {Dim::Angle, "angle", "rad"},
    {Dim::Frequency, "frequency", "Hz"},
};

}  // namespace

std::optional<Unit> parse_unit(std::string_view text) {
  for (const auto& u : kUnits)
    if (text == u.name) return u.unit;
  return std::nullopt;
}

std::vector<std::string> unit_names() {
  std::vector<std::string> out;
  for (const auto& u : kUnits) out.emplace_back(u.name);
  return out;
}

const char* dim_name(Dim d) {
  for (const auto& e : kDims)
    if (e.dim == d) return e.name;
  return "number";
}

std::optional<Dim> dim_from_name(std::string_view name) {
  for (const auto& e : kDims)
    if (name == e.name) return e.dim;
  return std::nullopt;
}

const char* si_unit(Dim d) {
  for (const auto& e : kDims)
    if (e.dim == d) return e.unit;
  return "";
}

}  // namespace norm
