#include "sim/occupancy.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "sim/scenario.h"

using namespace norm::sim;
namespace fs = std::filesystem;

namespace {
// A fresh folder `name` under the temporary directory, with `map.pgm`:
// w x h cells, `value(row, col)` each (254 free, 0 occupied).
template <class Value>
fs::path map_folder(const char* name, int w, int h, Value value) {
  fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream pgm(dir / "map.pgm", std::ios::binary);
  pgm << "P5\n# made by the test\n" << w << " " << h << "\n255\n";
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) pgm.put(static_cast<char>(value(r, c)));
  return dir;
}
}  // namespace

TEST_CASE("occupied cells become their boundary, merged into straight walls") {
  // one occupied cell in the middle of a 3x3 grid of 0.5 m cells
  std::vector<std::vector<bool>> g = {{false, false, false}, {false, true, false}, {false, false, false}};
  std::vector<Segment> w = grid_walls(g, 0.5, {0, 0});
  CHECK(w.size() == 4);  // a square around the cell
  double total = 0;
  for (const Segment& s : w) total += length(s.b - s.a);
  CHECK(total == doctest::Approx(2.0));
  // a row of five occupied cells: two long walls and two short ones
  std::vector<std::vector<bool>> row = {{true, true, true, true, true}};
  std::vector<Segment> r = grid_walls(row, 1.0, {10, 20});
  CHECK(r.size() == 4);
  CHECK(r[0].a == Vec2{10, 21});
  CHECK(r[0].b == Vec2{15, 21});
}

TEST_CASE("a scenario on a ROS map_server map") {
  // 20 x 10 cells of 0.5 m: free, with a wall across x = 5 m that leaves a gap at the top
  fs::path dir = map_folder("norm-occupancy-test", 20, 10, [](int r, int c) { return c == 10 && r >= 3 ? 0 : 254; });
  {
    std::ofstream yaml(dir / "map.yaml");
    yaml << "image: map.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    std::ofstream sc(dir / "scenario.yaml");
    sc << "name: on-a-map\noccupancy: map.yaml\nrobot: {start: [1, 1]}\nperson: {path: [[2, 4.5], [8, 4.5]]}\n";
  }
  std::vector<std::string> errors;
  std::optional<Scenario> s = load_scenario((dir / "scenario.yaml").string(), errors);
  std::string first = errors.empty() ? std::string() : errors[0];
  REQUIRE_MESSAGE(s.has_value(), first);
  CHECK(s->world.walls.size() == 4);            // the one wall, as a thin block
  CHECK(s->world.blocked({2, 1}, {8, 1}));      // through the wall
  CHECK_FALSE(s->world.blocked({2, 4.5}, {8, 4.5}));  // through the gap at the top
  // a broken map is reported on the scenario's key
  {
    std::ofstream yaml(dir / "bad.yaml");
    yaml << "image: nothing.pgm\nresolution: 0.5\n";
    std::ofstream sc(dir / "scenario2.yaml");
    sc << "name: bad\noccupancy: bad.yaml\nrobot: {start: [1, 1]}\nperson: {path: [[2, 4.5], [8, 4.5]]}\n";
  }
  errors.clear();
  CHECK_FALSE(load_scenario((dir / "scenario2.yaml").string(), errors).has_value());
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].find("scenario2.yaml:2:12: error: occupancy: ") == errors[0].find("scenario2.yaml"));
  CHECK(errors[0].find("image `nothing.pgm`: cannot open") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a map's resolution and origin must be finite: NaN and infinity are located errors") {
  fs::path dir = map_folder("norm-occupancy-nan-test", 4, 4, [](int, int) { return 254; });
  auto load = [&](const std::string& yaml) {
    std::ofstream(dir / "map.yaml") << yaml;
    std::vector<Segment> walls;
    std::string error;
    bool ok = load_ros_map((dir / "map.yaml").string(), walls, error);
    return ok ? std::string("ok") : error.substr(error.find("map.yaml"));
  };
  CHECK(load("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n") == "ok");
  CHECK(load("image: map.pgm\nresolution: nan\n") == "map.yaml:2:13: `resolution` must be a finite number");
  CHECK(load("image: map.pgm\nresolution: inf\n") == "map.yaml:2:13: `resolution` must be a finite number");
  CHECK(load("image: map.pgm\nresolution: 0.5\norigin: [nan, 0, 0]\n") ==
        "map.yaml:3:9: `origin` must be [x, y, yaw] with finite x and y within 1e6 m");
  CHECK(load("image: map.pgm\nresolution: 0.5\norigin: [0, 1e300, 0]\n").find("`origin` must be") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the PGM parser checks the header against the data before it allocates") {
  Pgm img;
  std::string e;
  CHECK(parse_pgm(std::string("P5\n2 1\n255\n\x00\xff", 13), img, e, 100));
  CHECK(img.pixels == std::vector<std::uint8_t>{0, 255});
  CHECK_FALSE(parse_pgm(std::string("P5\n2 1\n255X\x00\xff", 13), img, e, 100));
  CHECK(e == "a bad PGM header (no whitespace after the maximum)");
  CHECK_FALSE(parse_pgm(std::string("P5\n2 1\n100\n\x00\xff", 13), img, e, 100));
  CHECK(e == "a pixel value is over the header's maximum");
  CHECK_FALSE(parse_pgm("P2\n2 1\n100\n0 101\n", img, e, 100));
  CHECK(e == "a pixel value is over the header's maximum");
  CHECK_FALSE(parse_pgm("P5\n11 10\n255\n", img, e, 100));
  CHECK(e == "the image is 11 x 10 cells, over the limit of 100");
  CHECK_FALSE(parse_pgm("P5\n30000 1\n255\n", img, e, 1 << 30));
  CHECK(e == "the image is 30000 x 1 cells, over the limit of 20000 a side");
  CHECK_FALSE(parse_pgm("P5\n10 10\n255\n" + std::string(99, 'x'), img, e, 100));
  CHECK(e == "the image data is truncated");
  CHECK_FALSE(parse_pgm("P2\n2 2\n255\n1 2 3", img, e, 100));
  CHECK(e == "the image data is truncated");
  CHECK(parse_pgm("P2\n# a comment\n2 2\n255\n1 2 3 4\n", img, e, 100));
  CHECK(img.pixels == std::vector<std::uint8_t>{1, 2, 3, 4});
  CHECK_FALSE(parse_pgm("P5\n99999999999 1\n255\n", img, e, 100));  // the digits stop before overflow
  CHECK(e == "a bad PGM header (width, height, 8-bit maximum)");
}

namespace {

// A PNG file written by hand from the format's definition (8-bit grey, no
// filter, zlib "stored" blocks), so the reader is judged by bytes it did
// not make.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (char ch : s) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
template <class Value>
std::string png_gray(std::uint32_t w, std::uint32_t h, Value value) {
  std::string raw;
  for (std::uint32_t r = 0; r < h; ++r) {
    raw += '\0';  // filter: none
    for (std::uint32_t c = 0; c < w; ++c) raw += static_cast<char>(value(static_cast<int>(r), static_cast<int>(c)));
  }
  std::string z = "\x78\x01";
  std::uint32_t a = 1, b = 0;
  for (char ch : raw) a = (a + static_cast<unsigned char>(ch)) % 65521, b = (b + a) % 65521;
  for (std::size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    bool last = at + n >= raw.size();
    z += static_cast<char>(last ? 1 : 0);
    z += static_cast<char>(n & 0xff), z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xff), z += static_cast<char>((~n >> 8) & 0xff);
    z += raw.substr(at, n);
    if (last) break;
  }
  z += be32((b << 16) | a);
  std::string ihdr = be32(w) + be32(h) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

}  // namespace

TEST_CASE("a PNG map (map_server takes PNG too) gives the walls of the same PGM map") {
  auto wall = [](int r, int c) { return c == 10 && r >= 3 ? 0 : 254; };
  fs::path dir = map_folder("norm-png-test", 20, 10, wall);
  std::ofstream(dir / "map.png", std::ios::binary) << png_gray(20, 10, wall);
  for (const char* image : {"map.pgm", "map.png"}) {
    std::ofstream yaml(dir / (std::string(image) + ".yaml"));
    yaml << "image: " << image << "\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n";
  }
  std::vector<Segment> from_pgm, from_png;
  std::string error;
  REQUIRE(load_ros_map((dir / "map.pgm.yaml").string(), from_pgm, error));
  REQUIRE_MESSAGE(load_ros_map((dir / "map.png.yaml").string(), from_png, error), error);
  REQUIRE(from_png.size() == from_pgm.size());
  CHECK(from_png.size() == 4);
  for (std::size_t i = 0; i < from_png.size(); ++i) {
    CHECK(from_png[i].a == from_pgm[i].a);
    CHECK(from_png[i].b == from_pgm[i].b);
  }
  // broken and oversized images are refused with the reason
  Pgm img;
  std::string png = png_gray(20, 10, wall);
  CHECK_FALSE(parse_png(png.substr(0, png.size() / 2), img, error, 1 << 20));
  CHECK(error.find("PNG") != std::string::npos);
  CHECK_FALSE(parse_png(png_gray(300, 300, wall), img, error, 1000));
  CHECK(error == "the image is 300 x 300 pixels, over the limit of 20000 a side and 1000 in all");
  fs::remove_all(dir);
}
