#include "sim/world.h"

#include <doctest/doctest.h>

#include <random>

using namespace norm::sim;

TEST_CASE("segment distance and intersection") {
  Segment s{{0, 0}, {4, 0}};
  CHECK(distance(s, {2, 3}) == doctest::Approx(3));
  CHECK(distance(s, {-3, 4}) == doctest::Approx(5));  // beyond an end: to the end point
  CHECK(intersects(s, Segment{{2, -1}, {2, 1}}));
  CHECK(intersects(s, Segment{{4, 0}, {5, 5}}));      // touching at an end
  CHECK_FALSE(intersects(s, Segment{{0, 1}, {4, 1}}));
  CHECK(intersects(s, Segment{{3, 0}, {6, 0}}));      // collinear overlap
}

TEST_CASE("simple polygons") {
  CHECK(check_simple({{0, 0}, {4, 0}, {4, 3}, {0, 3}}) == "");
  CHECK(check_simple({{0, 0}, {4, 0}}) == "a polygon needs at least 3 vertices, it has 2");
  CHECK(check_simple({{0, 0}, {4, 3}, {4, 0}, {0, 3}}) == "edges 1 and 3 cross");  // a bow tie
  CHECK(check_simple({{0, 0}, {1, 1}, {2, 2}}) == "edges 1 and 3 overlap");  // flat: it folds onto itself
  CHECK(check_simple({{0, 0}, {0, 0}, {1, 1}}) == "vertices 1 and 2 are the same point");
  CHECK(check_simple({{0, 0}, {4, 0}, {2, 0}, {2, 3}}) == "edges 1 and 2 overlap");
  CHECK(signed_area({{0, 0}, {4, 0}, {4, 3}, {0, 3}}) == doctest::Approx(12));
  Polygon sq{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  CHECK(contains(sq, {1, 1}));
  CHECK(contains(sq, {4, 1}));  // on the boundary
  CHECK_FALSE(contains(sq, {5, 1}));
}

TEST_CASE("the distance field agrees with the exact distance") {
  std::vector<Segment> walls = {{{0, 0}, {20, 0}}, {{0, 5}, {20, 5}}, {{10, 0}, {10, 2}}, {{3, 3}, {6, 4.5}}};
  DistanceFieldConfig cfg;
  DistanceField f(walls, cfg);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-3, 23), y(-3, 8);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec2 p{x(rng), y(rng)};
    double exact = cfg.max_distance;
    for (const Segment& s : walls) exact = std::min(exact, distance(s, p));
    worst = std::max(worst, std::fabs(f.clearance(p) - exact));
  }
  // Bilinear interpolation of a 1-Lipschitz function on 5 cm cells.
  CHECK(worst < cfg.resolution);
  Vec2 g = f.gradient({5, 1});  // nearest wall: the floor at y = 0
  CHECK(g.y == doctest::Approx(1).epsilon(0.05));
  CHECK(f.clearance({1e6, 1e6}) == doctest::Approx(cfg.max_distance));  // off the grid: exact, clamped
}

TEST_CASE("regions give the topology; walls block lines") {
  World w;
  w.walls = {{{0, 0}, {10, 0}}, {{5, -5}, {5, -1}}};
  w.regions.push_back({"corridor-a", Topology::Corridor, {{0, 0}, {10, 0}, {10, 2}, {0, 2}}});
  w.regions.push_back({"crossing", Topology::OnIntersection, {{8, 0}, {12, 0}, {12, 4}, {8, 4}}});
  w.finish();
  CHECK(w.topology_at({1, 1}) == Topology::Corridor);
  CHECK(w.topology_at({11, 3}) == Topology::OnIntersection);
  CHECK(w.topology_at({9, 1}) == Topology::Corridor);  // the first region that contains it
  CHECK(w.topology_at({-5, -5}) == Topology::Open);
  CHECK(w.blocked({1, 1}, {1, -1}));
  CHECK_FALSE(w.blocked({1, 1}, {9, 1}));
  CHECK(topology_from_name("nearing-intersection") == Topology::NearingIntersection);
  CHECK_FALSE(topology_from_name("hall").has_value());
}

TEST_CASE("nearing an intersection by distance") {
  World w;
  w.regions.push_back({"crossing", Topology::OnIntersection, {{10, 0}, {12, 0}, {12, 3}, {10, 3}}});
  w.regions.push_back({"corridor", Topology::Corridor, {{0, 0}, {20, 0}, {20, 3}, {0, 3}}});
  CHECK(w.topology_at({7, 1.5}, 2.0) == Topology::Corridor);
  CHECK(w.topology_at({8.5, 1.5}, 2.0) == Topology::NearingIntersection);
  CHECK(w.topology_at({11, 1.5}, 2.0) == Topology::OnIntersection);
  CHECK(w.topology_at({8.5, 1.5}, 0) == Topology::Corridor);  // off: the regions alone
}
