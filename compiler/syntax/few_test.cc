// Few<T> against std::vector<T>: the same operations on both, the contents
// compared after each; and a counted element type, so that every element
// made is destroyed exactly once.
#include "compiler/syntax/few.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <new>
#include <string>
#include <vector>

namespace norm {
namespace {

// Counts the live objects; long strings, so that a missed destructor leaks
// (ASan) and a missed move copies nothing it should not. Its copy can be
// made to throw on the chosen one, as an allocation that fails would.
struct Counted {
  static inline int live = 0;
  static inline int copies_left = -1;  // -1: never throws
  std::string s;
  explicit Counted(std::string v = {}) : s(std::move(v)) { ++live; }
  Counted(const Counted& o) : s(o.s) {
    if (copies_left == 0) throw std::bad_alloc();
    if (copies_left > 0) --copies_left;
    ++live;
  }
  Counted(Counted&& o) noexcept : s(std::move(o.s)) { ++live; }
  Counted& operator=(const Counted&) = default;
  Counted& operator=(Counted&&) noexcept = default;
  ~Counted() { --live; }
  friend bool operator==(const Counted& a, const Counted& b) { return a.s == b.s; }
};

template <class T>
bool same(const Few<T>& f, const std::vector<T>& v) {
  if (f.size() != v.size() || f.empty() != v.empty()) return false;
  if (f.end() - f.begin() != static_cast<std::ptrdiff_t>(v.size())) return false;
  std::size_t i = 0;
  for (const T& x : f)
    if (!(x == v[i++])) return false;
  return true;
}

std::string text(std::uint32_t k) { return "element number " + std::to_string(k) + " of the list"; }

TEST_CASE("few: random operations match std::vector, and every element is destroyed once") {
  std::uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  {
    std::vector<Few<Counted>> fs(4);
    std::vector<std::vector<Counted>> vs(4);
    for (int step = 0; step < 20000; ++step) {
      std::size_t a = next() % 4, b = next() % 4;
      Few<Counted>& f = fs[a];
      std::vector<Counted>& v = vs[a];
      switch (next() % 10) {
        case 0: case 1: case 2: {
          std::string t = text(next());
          f.emplace_back(t);
          v.emplace_back(t);
          break;
        }
        case 3:  // an element of the list itself, as vector allows
          if (!v.empty()) {
            std::size_t i = next() % v.size();
            f.push_back(f[i]);
            v.push_back(Counted(v[i]));
          }
          break;
        case 4:
          if (!v.empty()) {
            f.pop_back();
            v.pop_back();
          }
          break;
        case 5:
          if (!v.empty()) {
            std::size_t i = next() % v.size();
            f.erase(f.begin() + i);
            v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
          }
          break;
        case 6:
          fs[b] = f;  // a copy (of itself when a == b)
          vs[b] = v;
          break;
        case 7:
          if (a != b) {  // a moved-from list is empty, as a moved-from vector is here
            fs[b] = std::move(f);
            vs[b] = std::move(v);
            REQUIRE(f.empty());
            v.clear();
          }
          break;
        case 8: {
          Few<Counted> moved(std::move(f));
          std::vector<Counted> mv(std::move(v));
          REQUIRE(f.empty());
          f = moved;
          v = mv;
          break;
        }
        case 9:
          if (next() % 8 == 0) {
            f.clear();
            v.clear();
          } else {
            std::size_t n = next() % 9;
            f.reserve(n);
            REQUIRE(f.capacity() >= n);
          }
          break;
      }
      // Adding within the capacity moves nothing, as in a vector.
      if (f.size() < f.capacity() && !f.empty()) {
        const Counted* first = &f[0];
        f.emplace_back("added within the capacity, then removed again");
        REQUIRE(&f[0] == first);
        f.pop_back();
      }
      // Equal lists are equal; changing one element makes them differ.
      Few<Counted> copy = f;
      REQUIRE(copy == f);
      if (!copy.empty()) {
        copy[next() % copy.size()].s += "!";
        REQUIRE_FALSE(copy == f);
      }
      for (std::size_t k = 0; k < 4; ++k) {
        REQUIRE(same(fs[k], vs[k]));
        REQUIRE(fs[k].capacity() >= fs[k].size());
      }
    }
    int in_vectors = 0;
    for (const auto& v : vs) in_vectors += static_cast<int>(v.size());
    int in_fews = 0;
    for (const auto& f : fs) in_fews += static_cast<int>(f.size());
    CHECK(in_fews == in_vectors);
    CHECK(Counted::live == in_fews + in_vectors);
  }
  CHECK(Counted::live == 0);
}

TEST_CASE("few: a copy that throws leaves the list as it was and leaks nothing") {
  {
    Few<Counted> f;
    Counted spare(text(0));
    for (int n = 0; n < 6; ++n) {  // in place (n = 0), then full (4) and with room (2, 3, 5)
      std::vector<std::string> before;
      for (const Counted& x : f) before.push_back(x.s);
      Counted::copies_left = 0;
      CHECK_THROWS_AS(f.push_back(spare), std::bad_alloc);
      Counted::copies_left = -1;
      REQUIRE(f.size() == before.size());
      for (std::size_t i = 0; i < before.size(); ++i) CHECK(f[i].s == before[i]);
      CHECK(Counted::live == static_cast<int>(f.size()) + 1);
      f.emplace_back(text(static_cast<std::uint32_t>(n) + 1));
    }
    for (int k = 0; k < 6; ++k) {  // a copy of the list that fails at its k-th element
      Counted::copies_left = k;
      CHECK_THROWS_AS(Few<Counted>{f}, std::bad_alloc);
      Counted::copies_left = -1;
      CHECK(Counted::live == static_cast<int>(f.size()) + 1);
    }
  }
  CHECK(Counted::live == 0);
}

TEST_CASE("few: one element stays in place; a second moves all to the heap") {
  Few<std::string> f;
  CHECK(f.capacity() == 1);
  f.emplace_back("first");
  const std::string* in_place = f.data();
  CHECK(static_cast<const void*>(in_place) >= static_cast<const void*>(&f));
  CHECK(static_cast<const void*>(in_place) < static_cast<const void*>(&f + 1));
  f.emplace_back("second");
  CHECK(static_cast<const void*>(f.data()) != static_cast<const void*>(in_place));
  CHECK(f.capacity() == 4);
  CHECK(f == Few<std::string>{"first", "second"});
  CHECK_FALSE(f == Few<std::string>{"first"});
  Few<std::string> g = std::move(f);
  CHECK(f.empty());
  CHECK(g.size() == 2);
  CHECK(g.back() == "second");
}

}  // namespace
}  // namespace norm
