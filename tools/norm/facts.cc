#include "tools/norm/facts.h"

#include <fmt/format.h>

#include <cmath>

#include "compiler/diag/printable.h"
#include "compiler/diag/suggest.h"
#include "runtime/network.h"

namespace norm::cli {
namespace {

struct Context {
  rt::Agent& agent;
  const FrameOptions& options;
  std::vector<std::string>* ignored;
  void ignore(std::string key) const {
    if (ignored) ignored->push_back(std::move(key));
  }
};

const Json* member(const Json& j, const char* key) {
  if (j.kind != Json::Kind::Object) return nullptr;
  for (const auto& [k, v] : j.members)
    if (k == key) return &v;
  return nullptr;
}

// A ROS time stamp, {sec, nanosec} or {secs, nsecs}: seconds, or -1.
double stamp_seconds(const Json* stamp) {
  if (!stamp) return -1;
  for (auto [s, ns] : {std::pair{"sec", "nanosec"}, std::pair{"secs", "nsecs"}}) {
    const Json* a = member(*stamp, s);
    const Json* b = member(*stamp, ns);
    if (a && b && a->kind == Json::Kind::Number && b->kind == Json::Kind::Number && a->number >= 0 &&
        b->number >= 0 && std::isfinite(a->number + b->number))
      return a->number + b->number * 1e-9;
  }
  return -1;
}

// One input object's attributes; false with `error`.
bool add_object(const std::string& input, const Json& o, const Context& cx, rt::Frame& f, std::string& error) {
  rt::Agent& agent = cx.agent;
  if (o.kind != Json::Kind::Object) {
    error = "`" + input + "` must be an object (or an array of objects)";
    return false;
  }
  rt::Frame::Object fo;
  fo.input = input;
  for (const auto& [k, v] : o.members) {
    if (!agent.attr(input, k).valid()) {
      if (!cx.options.ignore_unknown) {
        const rt::Network& nw = agent.network();
        std::vector<std::string> names;
        for (const rt::Slot& sl : nw.slots)
          if (sl.type == agent.input(input) && sl.origin == rt::Origin::Input) names.push_back(nw.sym(sl.name));
        std::string dym = did_you_mean(k, names);
        error = "`" + input + "` has no attribute ^" + k +
                (dym.empty() ? " (--ignore-unknown leaves unknown keys out)" : dym);
        return false;
      }
      cx.ignore(input + "." + k);
      continue;
    }
    switch (v.kind) {
      case Json::Kind::Bool: fo.attrs.emplace_back(k, rt::Val::boolean(v.boolean)); break;
      case Json::Kind::Number: {
        rt::AttrRef r = agent.attr(input, k);
        bool int_slot = r.valid() && agent.network().slots[r.slot].kind == rt::VKind::Int;
        // the conversion below is defined only inside int64's range
        if (int_slot && v.integral && !(v.number >= -9.2e18 && v.number <= 9.2e18)) {
          error = "^" + k + " of `" + input + "`: " + fmt::format("{}", v.number) + " is out of the integer range";
          return false;
        }
        if (int_slot && v.integral) fo.attrs.emplace_back(k, rt::Val::int_(static_cast<std::int64_t>(v.number)));
        else fo.attrs.emplace_back(k, rt::Val::real_(v.number));
        break;
      }
      case Json::Kind::String: fo.symbols.emplace_back(k, v.text); break;
      case Json::Kind::Null: break;  // absent
      default: error = "^" + k + " of `" + input + "`: a value must be a number, a bool or a string"; return false;
    }
  }
  f.objects.push_back(std::move(fo));
  return true;
}

bool convert(const Json& j, const Context& cx, rt::Frame& f, std::string& error, const FactLimits& limits) {
  rt::Agent& agent = cx.agent;
  if (j.kind != Json::Kind::Object) {
    error = "a frame is a JSON object: {\"environment\": {...}, \"agent\": [{...}, ...]}";
    return false;
  }
  std::size_t objects = 0;
  for (const auto& [k, v] : j.members) objects += v.kind == Json::Kind::Array ? v.items.size() : 1;
  if (objects > limits.max_objects) {
    error = fmt::format("the frame has {} objects, over the limit of {}", objects, limits.max_objects);
    return false;
  }
  f.objects.reserve(objects);
  for (const auto& [k, v] : j.members) {
    if (k == "time") {
      if (v.kind != Json::Kind::Number || !std::isfinite(v.number)) {
        error = "\"time\" must be a finite number of seconds";
        return false;
      }
      f.time = v.number;
      continue;
    }
    if (k == "header" || k == "stamp") continue;  // reserved: what a bridge adds
    if (agent.input(k) == rt::kNoId) {
      if (cx.options.ignore_unknown) {
        cx.ignore(k);
        continue;
      }
      std::vector<std::string> inputs;
      for (const rt::ObjType& t : agent.network().types)
        if (agent.input(agent.network().sym(t.name)) != rt::kNoId) inputs.push_back(agent.network().sym(t.name));
      std::string dym = did_you_mean(k, inputs);
      error = "unknown input `" + k + "`" + (dym.empty() ? " (--ignore-unknown leaves unknown keys out)" : dym);
      return false;
    }
    if (v.kind == Json::Kind::Array) {
      for (const Json& o : v.items)
        if (!add_object(k, o, cx, f, error)) return false;
    } else if (!add_object(k, v, cx, f, error)) {
      return false;
    }
  }
  if (f.time < 0) {
    const Json* header = member(j, "header");
    double t = stamp_seconds(member(j, "stamp"));
    f.time = t >= 0 ? t : stamp_seconds(header ? member(*header, "stamp") : nullptr);
  }
  return true;
}

}  // namespace

bool to_frame(const Json& j, rt::Agent& agent, rt::Frame& f, std::string& error, const FactLimits& limits,
              const FrameOptions& options, std::vector<std::string>* ignored) {
  Context cx{agent, options, ignored};
  bool ok = convert(j, cx, f, error, limits);
  if (!ok) error = printable(error, false);
  return ok;
}

}  // namespace norm::cli
