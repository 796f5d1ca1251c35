#include "sim/occupancy.h"

#include <cmath>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/text_file.h"
#include "sim/yaml.h"

namespace norm::sim {

std::vector<Segment> grid_walls(const std::vector<std::vector<bool>>& occ, double res, Vec2 origin) {
  std::vector<Segment> out;
  long h = static_cast<long>(occ.size()), w = h ? static_cast<long>(occ[0].size()) : 0;
  auto at = [&](long r, long c) { return r >= 0 && r < h && c >= 0 && c < w && occ[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]; };
  auto X = [&](long c) { return origin.x + static_cast<double>(c) * res; };
  auto Y = [&](long r) { return origin.y + static_cast<double>(h - r) * res; };  // top edge of row r
  // horizontal edges: between rows r-1 and r (at the top of row r)
  for (long r = 0; r <= h; ++r)
    for (long c = 0; c < w;) {
      if (at(r - 1, c) == at(r, c)) {
        ++c;
        continue;
      }
      long s = c;
      bool upper = at(r - 1, c);
      while (c < w && at(r - 1, c) != at(r, c) && at(r - 1, c) == upper) ++c;
      out.push_back({{X(s), Y(r)}, {X(c), Y(r)}});
    }
  // vertical edges: between columns c-1 and c
  for (long c = 0; c <= w; ++c)
    for (long r = 0; r < h;) {
      if (at(r, c - 1) == at(r, c)) {
        ++r;
        continue;
      }
      long s = r;
      bool left = at(r, c - 1);
      while (r < h && at(r, c - 1) != at(r, c) && at(r, c - 1) == left) ++r;
      out.push_back({{X(c), Y(s)}, {X(c), Y(r)}});
    }
  return out;
}

namespace {

bool read_pgm(const std::string& path, std::vector<std::vector<int>>& px, int& maxval, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error = "cannot open", false;
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") return error = "not a PGM file (P5 or P2)", false;
  auto next = [&](long& v) {
    while (true) {
      in >> std::ws;
      if (in.peek() == '#') {
        std::string skip;
        std::getline(in, skip);
        continue;
      }
      return static_cast<bool>(in >> v);
    }
  };
  long w, h, mv;
  if (!next(w) || !next(h) || !next(mv) || w <= 0 || h <= 0 || w > 20000 || h > 20000 || mv <= 0 || mv > 255)
    return error = "a bad PGM header (width, height, 8-bit maximum)", false;
  maxval = static_cast<int>(mv);
  px.assign(static_cast<std::size_t>(h), std::vector<int>(static_cast<std::size_t>(w)));
  if (magic == "P5") {
    in.get();  // the one whitespace after the header
    for (auto& row : px)
      for (int& v : row) {
        int c = in.get();
        if (c == EOF) return error = "the image data is truncated", false;
        v = c;
      }
  } else {
    for (auto& row : px)
      for (int& v : row) {
        long x;
        if (!next(x)) return error = "the image data is truncated", false;
        v = static_cast<int>(x);
      }
  }
  return true;
}

}  // namespace

bool load_ros_map(const std::string& path, std::vector<Segment>& walls, std::string& error) {
  std::string text;
  if (!read_text_file(path, text)) return error = path + ": cannot open the map", false;
  YamlNode root;
  YamlError ye;
  if (!parse_yaml(text, root, ye))
    return error = path + ":" + std::to_string(ye.line) + ":" + std::to_string(ye.col) + ": " + ye.message, false;
  auto field = [&](const char* k) -> const YamlNode* {
    for (const auto& [key, v] : root.members)
      if (key == k) return &v;
    return nullptr;
  };
  auto number = [&](const char* k, double def, bool required, double& out) {
    const YamlNode* n = field(k);
    if (!n) {
      if (required) error = path + ": `" + k + "` is missing";
      out = def;
      return !required;
    }
    char* end = nullptr;
    out = std::strtod(n->scalar.c_str(), &end);
    if (n->kind != YamlNode::Kind::Scalar || n->scalar.empty() || *end || !std::isfinite(out)) {
      error = path + ":" + std::to_string(n->line) + ":" + std::to_string(n->col) + ": `" + k +
              "` must be a finite number";
      return false;
    }
    return true;
  };
  const YamlNode* image = field("image");
  if (!image || image->kind != YamlNode::Kind::Scalar) return error = path + ": `image` is missing", false;
  double res, negate, occ_thresh;
  if (!number("resolution", 0, true, res) || !number("negate", 0, false, negate) ||
      !number("occupied_thresh", 0.65, false, occ_thresh))
    return false;
  if (res <= 0) return error = path + ": `resolution` must be positive", false;
  Vec2 origin;
  if (const YamlNode* o = field("origin")) {
    if (o->kind != YamlNode::Kind::Sequence || o->items.size() < 2)
      return error = path + ": `origin` must be [x, y, yaw]", false;
    double xy[2];
    for (int i = 0; i < 2; ++i) {
      char* end = nullptr;
      const std::string& t = o->items[static_cast<std::size_t>(i)].scalar;
      xy[i] = std::strtod(t.c_str(), &end);
      if (t.empty() || *end || !std::isfinite(xy[i]) || std::fabs(xy[i]) > 1e6)
        return error = path + ":" + std::to_string(o->line) + ":" + std::to_string(o->col) +
                       ": `origin` must be [x, y, yaw] with finite x and y within 1e6 m",
               false;
    }
    origin = {xy[0], xy[1]};
  }
  std::string img = (std::filesystem::path(path).parent_path() / image->scalar).string();
  std::vector<std::vector<int>> px;
  int maxval = 255;
  std::string e;
  if (!read_pgm(img, px, maxval, e)) return error = path + ": image `" + image->scalar + "`: " + e, false;
  std::vector<std::vector<bool>> occ(px.size());
  for (std::size_t r = 0; r < px.size(); ++r) {
    occ[r].resize(px[r].size());
    for (std::size_t c = 0; c < px[r].size(); ++c) {
      double p = static_cast<double>(px[r][c]) / maxval;
      double occupancy = negate != 0 ? p : 1 - p;  // map_server: dark is occupied unless negated
      occ[r][c] = occupancy > occ_thresh;
    }
  }
  walls = grid_walls(occ, res, origin);
  return true;
}

}  // namespace norm::sim
