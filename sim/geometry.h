// Plane geometry for the simulator: points, wall segments, polygons. Plain
// values in metres; no allocation beyond the polygons' vectors.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace norm::sim {

struct Vec2 {
  double x = 0, y = 0;  // m
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double k) const { return {x * k, y * k}; }
  friend bool operator==(Vec2, Vec2) = default;
};
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm2(Vec2 a) { return dot(a, a); }
inline double length(Vec2 a) { return std::sqrt(norm2(a)); }

struct Segment {
  Vec2 a, b;  // m
};

// The closest point of a segment to p, and the distance to it (m).
Vec2 closest_point(const Segment& s, Vec2 p);
double distance(const Segment& s, Vec2 p);
// Whether two closed segments share a point (touching counts).
bool intersects(const Segment& s, const Segment& t);

using Polygon = std::vector<Vec2>;  // vertices in order, not closed (last != first)

// Signed area (m^2): positive when counter-clockwise.
double signed_area(const Polygon& poly);
// "" when the polygon is simple (3+ vertices, non-zero area, no edge meets
// another except its neighbours at their shared vertex); otherwise what is
// wrong, naming the edges by their first vertex ("edges 1 and 3 cross").
std::string check_simple(const Polygon& poly);
// Point in polygon (even-odd rule; points on the boundary count as inside).
bool contains(const Polygon& poly, Vec2 p);

}  // namespace norm::sim
