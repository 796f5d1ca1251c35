// Random perception frames over a program's inputs, for the tests that run
// two implementations side by side (the Soar export's round trip, and
// bench/soar_compare.cc against Soar itself): every input with zero to
// three objects (`multiple`) or mostly one, optional attributes left out at
// times, unique values kept unique, and numbers on, beside and between the
// constants the conditions compare with.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "compiler/sema/program.h"
#include "norm/agent.h"
#include "tests/unit/rng.h"

namespace norm::test {

// The numbers the program's conditions compare with: frames sit on them,
// beside them and between them.
inline void constants(const std::vector<norm::Condition>& cs, std::vector<double>& out) {
  for (const norm::Condition& c : cs) {
    constants(c.conjunction, out);
    for (const norm::AttrCondition& ac : c.pattern.attrs)
      for (const norm::ValueTest& t : ac.tests) {
        if (!t.is_var && t.value.kind == norm::TypeKind::Real) out.push_back(t.value.real);
        if (t.is_var) out.push_back(t.offset);
      }
  }
}

inline norm::rt::Val random_real(Rng& rng, const std::vector<double>& pool) {
  if (pool.empty() || rng.chance(20)) return norm::rt::Val::real_(static_cast<double>(rng.below(1000)) / 100.0);
  double c = rng.pick(pool);
  static const double jitter[] = {0, 0, -0.25, 0.25, -1, 1};
  return norm::rt::Val::real_(std::max(0.0, c + jitter[rng.below(6)]));
}

// A random frame over the program's inputs.
inline norm::rt::Frame random_frame(const norm::Program& p, Rng& rng, const std::vector<double>& pool, double time) {
  norm::rt::Frame f;
  f.time = time;
  for (const norm::Attribute& link : p.types[norm::kStateType].attrs) {
    if (link.origin != norm::AttrOrigin::Input || link.type.kind != norm::TypeKind::Object) continue;
    const norm::ObjectType& t = p.types[link.type.id];
    std::size_t n = link.multiple ? (rng.chance(10) ? 0 : 1 + rng.below(3)) : (rng.chance(97) ? 1 : 0);
    std::size_t holder = rng.chance(85) && n > 0 ? rng.below(n) : n;  // who holds a unique bool (n: nobody)
    for (std::size_t i = 0; i < n; ++i) {
      norm::rt::Frame::Object o;
      o.input = link.name;
      for (const norm::Attribute& a : t.attrs) {
        if (a.optional && rng.chance(15)) continue;
        switch (a.type.kind) {
          case norm::TypeKind::Bool:
            o.attrs.push_back({a.name, norm::rt::Val::boolean(a.unique ? i == holder : rng.chance(50))});
            break;
          case norm::TypeKind::Int:
            o.attrs.push_back({a.name, norm::rt::Val::int_(a.unique ? static_cast<std::int64_t>(i + 1)
                                                                    : static_cast<std::int64_t>(rng.below(4)))});
            break;
          case norm::TypeKind::Real: o.attrs.push_back({a.name, random_real(rng, pool)}); break;
          case norm::TypeKind::Enum: {
            const auto& values = p.enums[a.type.id].values;
            o.symbols.push_back({a.name, a.unique ? values[i % values.size()] : rng.pick(values)});
            break;
          }
          case norm::TypeKind::String: o.symbols.push_back({a.name, rng.chance(50) ? "x" : "y"}); break;
          case norm::TypeKind::Object: break;
        }
      }
      f.objects.push_back(std::move(o));
    }
  }
  return f;
}

}  // namespace norm::test
