// The runtime's values: what a working-memory element holds. Small, plain,
// comparable without allocation. Numbers are in SI units, as in the checked
// program; enum values are indices into their enum; strings are symbols of
// the agent's symbol table (the network's symbols first).
#pragma once

#include <cstdint>
#include <cstring>

namespace norm::rt {

enum class VKind : std::uint8_t { None, Bool, Int, Real, Enum, String, Object };

struct Val {
  VKind kind = VKind::None;
  std::uint32_t aux = 0;  // Enum: the enum's index; otherwise 0
  union {
    double real;
    std::int64_t integer;  // Bool (0/1), Int, Enum (value index), String (symbol), Object (id)
  };
  Val() : integer(0) {}

  static Val none() { return Val(); }
  static Val boolean(bool b) { Val v; v.kind = VKind::Bool; v.integer = b; return v; }
  static Val int_(std::int64_t i) { Val v; v.kind = VKind::Int; v.integer = i; return v; }
  static Val real_(double d) { Val v; v.kind = VKind::Real; v.real = d; return v; }
  static Val enum_(std::uint32_t e, std::int64_t i) {
    Val v; v.kind = VKind::Enum; v.aux = e; v.integer = i; return v;
  }
  static Val string(std::uint32_t sym) { Val v; v.kind = VKind::String; v.integer = sym; return v; }
  static Val object(std::uint32_t id) { Val v; v.kind = VKind::Object; v.integer = id; return v; }

  // Bitwise identity (reals compare by bits: -0 and 0 are different keys,
  // but NaN never gets into working memory).
  bool same(const Val& o) const {
    if (kind != o.kind || aux != o.aux) return false;
    if (kind == VKind::Real) return real == o.real;
    return integer == o.integer;
  }
  std::uint64_t bits() const {
    std::uint64_t b;
    std::memcpy(&b, &integer, sizeof b);
    if (kind == VKind::Real && real == 0) b = 0;  // -0 == 0
    return b;
  }
  std::uint64_t hash() const {
    std::uint64_t h = bits() ^ (std::uint64_t(kind) << 56) ^ (std::uint64_t(aux) << 32);
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
  }
};

// The relations of the language (same order as the compiler's Rel).
enum class Rel : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge, SameType };

// Compares two values. Strings compare by symbol for = and <>; their order
// needs their text, which the caller supplies through `order` (may be
// null: then strings are only equal or not). Inline: it is the inner loop
// of matching.
using StringOrder = int (*)(const void* ctx, std::int64_t a, std::int64_t b);
inline bool compare(const Val& a, Rel rel, const Val& b, StringOrder order = nullptr,
                    const void* ctx = nullptr) {
  if (rel == Rel::SameType) return a.kind == b.kind && a.aux == b.aux;
  if (a.kind != b.kind || a.aux != b.aux) return rel == Rel::Ne;
  int c;
  if (a.kind == VKind::Real) {
    c = a.real < b.real ? -1 : a.real > b.real ? 1 : 0;
  } else if (a.kind == VKind::String || a.kind == VKind::Object) {
    if (a.integer == b.integer) c = 0;
    else if (rel == Rel::Eq || rel == Rel::Ne) c = 1;
    else if (a.kind == VKind::String && order) c = order(ctx, a.integer, b.integer);
    else return false;  // identifiers have no order; strings need their text
  } else {
    c = a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0;
  }
  switch (rel) {
    case Rel::Eq: return c == 0;
    case Rel::Ne: return c != 0;
    case Rel::Lt: return c < 0;
    case Rel::Le: return c <= 0;
    case Rel::Gt: return c > 0;
    case Rel::Ge: return c >= 0;
    case Rel::SameType: return true;
  }
  return false;
}

}  // namespace norm::rt
