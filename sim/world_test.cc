#include "sim/world.h"

#include <doctest/doctest.h>

#include <random>

using namespace norm::sim;

namespace {

// The largest gap between the field and the exact distance (every wall
// scanned: the oracle) over `n` random points of the box [x0, x1] x [y0, y1].
double worst_error(const DistanceField& f, const std::vector<Segment>& walls, int n, double x0, double x1, double y0,
                   double y1, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(x0, x1), y(y0, y1);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    Vec2 p{x(rng), y(rng)};
    double exact = f.config().max_distance;
    for (const Segment& s : walls) exact = std::min(exact, distance(s, p));
    worst = std::max(worst, std::fabs(f.clearance(p) - exact));
  }
  return worst;
}

}  // namespace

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
  // Bilinear interpolation of a 1-Lipschitz function on 5 cm cells.
  CHECK(worst_error(f, walls, 20000, -3, 23, -3, 8, rng) < cfg.resolution);
  Vec2 g = f.gradient({5, 1});  // nearest wall: the floor at y = 0
  CHECK(g.y == doctest::Approx(1).epsilon(0.05));
  CHECK(f.clearance({1e6, 1e6}) == doctest::Approx(cfg.max_distance));  // off the grid: exact, clamped
}

TEST_CASE("a field over very many walls is coarser but still within a cell of the exact distance") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> at(-50, 50), len(0.1, 1.0);
  std::vector<Segment> walls;
  for (int i = 0; i < 100000; ++i) {
    Vec2 a{at(rng), at(rng)};
    walls.push_back({a, {a.x + len(rng), a.y + len(rng) - 0.5}});
  }
  DistanceFieldConfig cfg;
  DistanceField f(walls, cfg);
  CHECK(f.config().resolution > cfg.resolution);  // coarser: the build is bounded
  CHECK(f.config().resolution < 0.2);
  CHECK(worst_error(f, walls, 300, -45, 45, -45, 45, rng) < f.config().resolution);
  // and far off the grid, where it answers without scanning the walls
  CHECK(worst_error(f, walls, 300, 60, 1e5, -1e5, 1e5, rng) == 0);
  // a map of a few walls keeps its resolution
  CHECK(DistanceField({{{0, 0}, {20, 0}}}, cfg).config().resolution == cfg.resolution);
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

TEST_CASE("blocked() through the wall grid agrees with scanning every wall") {
  // Random walls (some axis-aligned, some touching, some long) and random
  // queries, short and long, against a plain scan written here.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 45), step(-1.5, 1.5);
  for (int map = 0; map < 20; ++map) {
    World w;
    int n = 5 + map * 10;
    for (int i = 0; i < n; ++i) {
      Vec2 a{u(rng), u(rng)};
      Vec2 b = i % 3 == 0 ? Vec2{a.x, u(rng)} : i % 3 == 1 ? a + Vec2{step(rng) * 4, step(rng) * 4} : Vec2{u(rng), u(rng)};
      w.walls.push_back({a, b});
    }
    w.walls.push_back({w.walls[0].b, {w.walls[0].b.x + 3, w.walls[0].b.y}});  // touching a wall's end
    w.finish();
    auto scan = [&](Vec2 a, Vec2 b) {
      for (const Segment& s : w.walls)
        if (intersects(s, Segment{a, b})) return true;
      return false;
    };
    int hits = 0;
    for (int q = 0; q < 2000; ++q) {
      Vec2 a{u(rng), u(rng)};
      Vec2 b = q % 2 ? a + Vec2{step(rng), step(rng)} : Vec2{u(rng), u(rng)};
      if (q % 50 == 0) b = a;  // a point
      if (q % 97 == 0) a = w.walls[static_cast<std::size_t>(q) % w.walls.size()].a;  // through a wall's end
      bool expect = scan(a, b);
      hits += expect;
      CAPTURE(map);
      CAPTURE(q);
      REQUIRE(w.blocked(a, b) == expect);
    }
    CHECK(hits > 20);
    // walls changed after finish(): the plain scan, still right
    w.walls.push_back({{-100, -100}, {-90, -90}});
    CHECK(w.blocked({-95, -100}, {-95, -80}));
  }
}
