// Agent::set_frame: a whole perception frame, checked before anything
// changes, then applied as the smallest set of changes (objects of one
// input are matched by position, so a moving person is one object whose
// ^distance changes, not a new object each frame).
#include <algorithm>
#include <tuple>

#include "runtime/agent_impl.h"

namespace norm::rt {

namespace {

struct Resolved {
  std::uint32_t type;
  std::vector<std::pair<std::uint32_t, Val>> attrs;
};

// Unique attributes: at most one object holds each value (a bool: true).
// The values of unique slots are sorted, so equal ones are neighbours: a
// frame of n objects costs n log n, not n^2 (frames may hold many people).
Status check_unique(const Network& nw, const std::vector<Resolved>& objs) {
  struct Held {
    std::uint32_t slot;
    VKind kind;
    std::uint32_t aux;
    std::uint64_t bits;
    std::size_t object;
    const Val* val;
  };
  std::vector<Held> held;
  for (std::size_t i = 0; i < objs.size(); ++i)
    for (const auto& [s, v] : objs[i].attrs)
      if (nw.slots[s].unique && !(v.kind == VKind::Bool && v.integer == 0))
        held.push_back({s, v.kind, static_cast<std::uint32_t>(v.aux), v.bits(), i, &v});
  auto key = [](const Held& h) { return std::tie(h.slot, h.kind, h.aux, h.bits, h.object); };
  std::sort(held.begin(), held.end(), [&](const Held& a, const Held& b) { return key(a) < key(b); });
  const Held* first = nullptr;  // the clash of the lowest-numbered objects is reported
  const Held* second = nullptr;
  for (std::size_t k = 1; k < held.size(); ++k) {
    const Held &a = held[k - 1], &b = held[k];
    if (a.slot != b.slot || !a.val->same(*b.val)) continue;
    if (!first || std::pair(a.object, b.object) < std::pair(first->object, second->object)) first = &a, second = &b;
  }
  if (!first) return {};
  return Status::fail("objects " + std::to_string(first->object + 1) + " and " + std::to_string(second->object + 1) +
                      ": ^" + nw.sym(nw.slots[first->slot].name) + " is unique, both have " +
                      nw.format(*first->val, nw.slots[first->slot].dim));
}

}  // namespace

Status Agent::set_frame(const Frame& f) {
  Impl& m = *impl_;
  const Network& nw = *m.net;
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
  if (Status st = check_unique(nw, objs); !st.ok()) return st;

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
