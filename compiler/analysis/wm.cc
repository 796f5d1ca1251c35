#include "compiler/analysis/wm.h"

#include <fmt/format.h>

namespace norm {

WorkingMemory WorkingMemory::empty(const Program& p) {
  WorkingMemory wm;
  wm.state.resize(p.types[kStateType].attrs.size());
  wm.derived.resize(p.types[kStateType].attrs.size());
  return wm;
}

std::string format_wm(const Program& p, const WorkingMemory& wm) {
  std::string out;
  const ObjectType& st = p.types[kStateType];
  for (std::size_t a = 0; a < st.attrs.size(); ++a) {
    if (a >= wm.state.size() || !wm.state[a]) continue;
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", st.attrs[a].name, p.format(*wm.state[a]));
  }
  for (std::size_t a = 0; a < st.attrs.size(); ++a) {
    if (a >= wm.derived.size()) continue;
    for (const Value& v : wm.derived[a])
      out += fmt::format("{}{}={}", out.empty() ? "" : " ", st.attrs[a].name, p.format(v));
  }
  for (const WmObject& o : wm.objects) {
    const ObjectType& t = p.types[o.type];
    out += fmt::format("{}| {}:", out.empty() ? "" : " ", t.name);
    for (std::size_t a = 0; a < t.attrs.size(); ++a)
      if (a < o.attrs.size() && o.attrs[a])
        out += fmt::format(" {}={}", t.attrs[a].name, p.format(*o.attrs[a]));
  }
  return out.empty() ? "(empty)" : out;
}

}  // namespace norm
