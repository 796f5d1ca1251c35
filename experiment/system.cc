#include "experiment/system.h"

namespace norm::exp {

const char* system_name(System s) {
  switch (s) {
    case System::BaselineSlow:
      return "baseline-slow";
    case System::BaselineFast:
      return "baseline-fast";
    case System::Norms:
      return "norms";
    case System::NormsSmooth:
      return "norms-smooth";
  }
  return "?";
}

const std::vector<System>& all_systems() {
  static const std::vector<System> all = {System::BaselineSlow, System::BaselineFast, System::Norms,
                                          System::NormsSmooth};
  return all;
}

bool parse_system(std::string_view name, System& out) {
  for (System s : all_systems())
    if (name == system_name(s)) return out = s, true;
  return false;
}

}  // namespace norm::exp
