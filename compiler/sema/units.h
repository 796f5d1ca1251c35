// Physical dimensions and the units the language accepts. Numbers are kept
// in SI base units; a unit is a dimension and a scale to SI.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace norm {

enum class Dim : unsigned char { Number, Length, Time, Speed, Acceleration, Angle, Frequency };

struct Unit {
  Dim dim;
  double to_si;  // value_in_si = value * to_si
};

// "m", "s", "m/s", "m/s^2", "rad", "deg", "Hz"; nullopt for anything else.
std::optional<Unit> parse_unit(std::string_view text);
std::vector<std::string> unit_names();

// The type names of dimensions: "length", "speed", ... and back.
const char* dim_name(Dim d);
std::optional<Dim> dim_from_name(std::string_view name);
// The SI unit a dimension is printed in ("m/s"); "" for Number.
const char* si_unit(Dim d);

}  // namespace norm
