// The systems an experiment compares: the thesis's two Nav2 baselines
// (a fixed speed limit, the waypoint always behind the person), the norms
// choosing the navigator's settings (the thesis's Soar system), and the
// same norms with the navigator's smooth reconfiguration (our addition).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace norm::exp {

enum class System : std::uint8_t { BaselineSlow, BaselineFast, Norms, NormsSmooth };

const char* system_name(System s);  // "baseline-slow", "baseline-fast", "norms", "norms-smooth"
bool parse_system(std::string_view name, System& out);
// Every system, in the order of the tables.
const std::vector<System>& all_systems();
inline bool norm_driven(System s) {
  return s == System::Norms || s == System::NormsSmooth;
}

}  // namespace norm::exp
