#include "sim/geometry.h"

#include <algorithm>

namespace norm::sim {

Vec2 closest_point(const Segment& s, Vec2 p) {
  Vec2 d = s.b - s.a;
  double len2 = norm2(d);
  if (len2 == 0) return s.a;
  double t = std::clamp(dot(p - s.a, d) / len2, 0.0, 1.0);
  return s.a + d * t;
}

double distance(const Segment& s, Vec2 p) { return length(p - closest_point(s, p)); }

namespace {
int orientation(Vec2 a, Vec2 b, Vec2 c) {
  double v = cross(b - a, c - a);
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
}  // namespace

bool intersects(const Segment& s, const Segment& t) {
  int o1 = orientation(s.a, s.b, t.a), o2 = orientation(s.a, s.b, t.b);
  int o3 = orientation(t.a, t.b, s.a), o4 = orientation(t.a, t.b, s.b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(s.a, s.b, t.a)) return true;
  if (o2 == 0 && on_segment(s.a, s.b, t.b)) return true;
  if (o3 == 0 && on_segment(t.a, t.b, s.a)) return true;
  if (o4 == 0 && on_segment(t.a, t.b, s.b)) return true;
  return false;
}

double signed_area(const Polygon& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return a / 2;
}

std::string check_simple(const Polygon& poly) {
  std::size_t n = poly.size();
  if (n < 3) return "a polygon needs at least 3 vertices, it has " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i)
    if (poly[i] == poly[(i + 1) % n]) return "vertices " + std::to_string(i + 1) + " and " +
                                             std::to_string((i + 1) % n + 1) + " are the same point";
  for (std::size_t i = 0; i < n; ++i) {
    Segment e{poly[i], poly[(i + 1) % n]};
    for (std::size_t j = i + 1; j < n; ++j) {
      bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      Segment f{poly[j], poly[(j + 1) % n]};
      if (neighbours) {
        // neighbours share one vertex; they must not overlap beyond it
        Vec2 shared = j == i + 1 ? e.b : e.a;
        Vec2 other_e = j == i + 1 ? e.a : e.b, other_f = j == i + 1 ? f.b : f.a;
        if (orientation(shared, other_e, other_f) == 0 && dot(other_e - shared, other_f - shared) > 0)
          return "edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " overlap";
        continue;
      }
      if (intersects(e, f)) return "edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " cross";
    }
  }
  if (std::fabs(signed_area(poly)) < 1e-12) return "the polygon has no area (its vertices are on a line)";
  return "";
}

bool contains(const Polygon& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    Vec2 a = poly[i], b = poly[j];
    if (distance(Segment{a, b}, p) < 1e-12) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace norm::sim
