// Agent::set_frame: a whole perception frame, checked before anything
// changes, then applied as the smallest set of changes (objects of one
// input are matched by position, so a moving person is one object whose
// ^distance changes, not a new object each frame).
#include <algorithm>

#include "runtime/agent_impl.h"

namespace norm::rt {

Status Agent::set_frame(const Frame& f) {
  Impl& m = *impl_;
  const Network& nw = *m.net;
  struct Resolved {
    std::uint32_t type;
    std::vector<std::pair<std::uint32_t, Val>> attrs;
  };
  std::vector<Resolved> objs;
  std::vector<std::uint32_t> per_type(nw.types.size(), 0);
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    const Frame::Object& o = f.objects[i];
    std::string where = "object " + std::to_string(i + 1) + " (" + o.input + ")";
    std::uint32_t t = input(o.input);
    if (t == kNoId) return Status::fail(where + ": unknown input `" + o.input + "`");
    const ObjType& ty = nw.types[t];
    if (!nw.slots[ty.link].multiple && per_type[t] > 0)
      return Status::fail(where + ": input `" + o.input + "` is not `multiple` and appears twice");
    ++per_type[t];
    Resolved r{t, {}};
    auto add = [&](const std::string& name, Val v) -> Status {
      std::uint32_t s = nw.find_slot(t, name);
      if (s == kNil) return Status::fail(where + ": `" + o.input + "` has no attribute ^" + name);
      for (const auto& [slot, val] : r.attrs)
        if (slot == s) return Status::fail(where + ": ^" + name + " is given twice");
      Status st = m.check_value(s, v);
      if (!st.ok()) return Status::fail(where + ": " + st.error);
      r.attrs.emplace_back(s, v);
      return {};
    };
    for (const auto& [name, v] : o.attrs) {
      Status st = add(name, v);
      if (!st.ok()) return st;
    }
    for (const auto& [name, text] : o.symbols) {
      std::uint32_t s = nw.find_slot(t, name);
      if (s == kNil) return Status::fail(where + ": `" + o.input + "` has no attribute ^" + name);
      Val v;
      if (nw.slots[s].kind == VKind::Enum) {
        v = enum_value({s}, text);
        if (v.kind == VKind::None) {
          const Enum& e = nw.enums[nw.slots[s].ref];
          std::string vals;
          for (std::uint32_t k = 0; k < e.n_values; ++k) vals += (k ? ", " : "") + nw.sym(nw.enum_values[e.first_value + k]);
          return Status::fail(where + ": ^" + name + " `" + text + "` is not a value of " + nw.sym(e.name) +
                              " (" + vals + ")");
        }
      } else if (nw.slots[s].kind == VKind::String) {
        v = string_value(text);
      } else {
        return Status::fail(where + ": ^" + name + " wants a " +
                            (nw.slots[s].kind == VKind::Bool ? "bool" : "number") + ", not the text \"" + text + "\"");
      }
      Status st = add(name, v);
      if (!st.ok()) return st;
    }
    for (std::uint32_t s = ty.first_slot; s < ty.first_slot + ty.n_slots; ++s) {
      if (nw.slots[s].optional) continue;
      bool given = std::any_of(r.attrs.begin(), r.attrs.end(), [&](const auto& a) { return a.first == s; });
      if (!given) return Status::fail(where + ": ^" + nw.sym(nw.slots[s].name) + " is missing (it is not optional)");
    }
    objs.push_back(std::move(r));
  }
  // unique attributes: at most one object holds each value (bool: true)
  for (std::size_t i = 0; i < objs.size(); ++i)
    for (const auto& [s, v] : objs[i].attrs) {
      if (!nw.slots[s].unique || (v.kind == VKind::Bool && v.integer == 0)) continue;
      for (std::size_t j = i + 1; j < objs.size(); ++j)
        for (const auto& [s2, v2] : objs[j].attrs)
          if (s2 == s && v2.same(v))
            return Status::fail("objects " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + ": ^" +
                                nw.sym(nw.slots[s].name) + " is unique, both have " + nw.format(v, nw.slots[s].dim));
    }

  // Apply: pair by position within each input.
  if (f.time >= 0) set_time(f.time);
  for (std::uint32_t t = 1; t < nw.types.size(); ++t) {
    std::vector<const Resolved*> mine;
    for (const Resolved& r : objs)
      if (r.type == t) mine.push_back(&r);
    std::vector<std::uint32_t> existing = m.by_type[t];
    for (std::size_t k = mine.size(); k < existing.size(); ++k) m.drop_object(existing[k]);
    for (std::size_t k = 0; k < mine.size(); ++k) {
      std::uint32_t id = k < existing.size() ? existing[k] : m.new_object(t);
      const ObjType& ty = nw.types[t];
      for (std::uint32_t s = ty.first_slot; s < ty.first_slot + ty.n_slots; ++s) {
        const Val* v = nullptr;
        for (const auto& [slot, val] : mine[k]->attrs)
          if (slot == s) v = &val;
        if (v) m.put(id, s, *v);
        else m.take(id, s);
      }
    }
  }
  return {};
}

}  // namespace norm::rt
