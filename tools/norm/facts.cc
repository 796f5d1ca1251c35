#include "tools/norm/facts.h"

#include <fmt/format.h>

#include <cmath>

#include "compiler/diag/printable.h"
#include "runtime/network.h"

namespace norm::cli {
namespace {

// One input object's attributes; false with `error`.
bool add_object(const std::string& input, const Json& o, rt::Agent& agent, rt::Frame& f, std::string& error) {
  if (o.kind != Json::Kind::Object) {
    error = "`" + input + "` must be an object (or an array of objects)";
    return false;
  }
  rt::Frame::Object fo;
  fo.input = input;
  for (const auto& [k, v] : o.members) {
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

bool convert(const Json& j, rt::Agent& agent, rt::Frame& f, std::string& error, const FactLimits& limits) {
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
    if (agent.input(k) == rt::kNoId) {
      error = "unknown input `" + k + "`";
      return false;
    }
    if (v.kind == Json::Kind::Array) {
      for (const Json& o : v.items)
        if (!add_object(k, o, agent, f, error)) return false;
    } else if (!add_object(k, v, agent, f, error)) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool to_frame(const Json& j, rt::Agent& agent, rt::Frame& f, std::string& error, const FactLimits& limits) {
  bool ok = convert(j, agent, f, error, limits);
  if (!ok) error = printable(error, false);
  return ok;
}

}  // namespace norm::cli
