#include "sim/occupancy.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/text_file.h"
#include "sim/yaml.h"

namespace norm::sim {

std::vector<Segment> grid_walls(const std::vector<std::vector<bool>>& occ, double res, Vec2 origin,
                                std::size_t max_walls) {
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
      if (out.size() > max_walls) return out;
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
      if (out.size() > max_walls) return out;
    }
  return out;
}

namespace {

// The PGM header's whitespace and comments, then a decimal number.
class PgmHeader {
 public:
  explicit PgmHeader(const std::string& t) : t_(t) {}
  bool number(long& v) {
    while (at_ < t_.size()) {
      if (std::isspace(static_cast<unsigned char>(t_[at_]))) ++at_;
      else if (t_[at_] == '#') while (at_ < t_.size() && t_[at_] != '\n') ++at_;
      else break;
    }
    std::size_t start = at_;
    v = 0;
    while (at_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[at_])) && at_ - start < 9)
      v = v * 10 + (t_[at_++] - '0');
    return at_ > start && !(at_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[at_])));
  }
  std::size_t& at() { return at_; }

 private:
  const std::string& t_;
  std::size_t at_ = 2;  // after the magic number
};

}  // namespace

bool parse_pgm(const std::string& bytes, Pgm& img, std::string& error, std::size_t max_cells) {
  bool binary = bytes.compare(0, 2, "P5") == 0;
  if (!binary && bytes.compare(0, 2, "P2") != 0) return error = "not a PGM file (P5 or P2)", false;
  PgmHeader in(bytes);
  long w, h, mv;
  if (!in.number(w) || !in.number(h) || !in.number(mv) || w <= 0 || h <= 0 || mv <= 0 || mv > 255)
    return error = "a bad PGM header (width, height, 8-bit maximum)", false;
  if (w > InputLimits::kMapSide || h > InputLimits::kMapSide)
    return error = "the image is " + std::to_string(w) + " x " + std::to_string(h) + " cells, over the limit of " +
                   std::to_string(InputLimits::kMapSide) + " a side",
           false;
  if (static_cast<unsigned long long>(w) * static_cast<unsigned long long>(h) > max_cells)
    return error = "the image is " + std::to_string(w) + " x " + std::to_string(h) + " cells, over the limit of " +
                   std::to_string(max_cells),
           false;
  std::size_t cells = static_cast<std::size_t>(w * h);
  std::size_t& at = in.at();
  // P5: exactly one whitespace, then a byte a cell; P2: at least a digit and a space a cell
  std::size_t need = binary ? cells + 1 : 2 * cells - 1;
  if (bytes.size() - std::min(bytes.size(), at) < need) return error = "the image data is truncated", false;
  img.width = w, img.height = h, img.maxval = static_cast<int>(mv);
  img.pixels.assign(cells, 0);
  if (binary) {
    if (!std::isspace(static_cast<unsigned char>(bytes[at])))
      return error = "a bad PGM header (no whitespace after the maximum)", false;
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(at + 1), cells, img.pixels.begin());
    if (std::any_of(img.pixels.begin(), img.pixels.end(), [&](std::uint8_t v) { return v > mv; }))
      return error = "a pixel value is over the header's maximum", false;
    return true;
  }
  for (std::uint8_t& v : img.pixels) {
    long x;
    if (!in.number(x)) return error = "the image data is truncated or not numbers", false;
    if (x > mv) return error = "a pixel value is over the header's maximum", false;
    v = static_cast<std::uint8_t>(x);
  }
  return true;
}

bool load_ros_map(const std::string& path, std::vector<Segment>& walls, std::string& error) {
  std::string text;
  if (std::string why = read_text_file(path, text); !why.empty())
    return error = path + ": " + why, false;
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
  if (!(res > 0 && res <= 100)) return error = path + ": `resolution` must be more than 0 and at most 100 m a cell", false;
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
  std::string img = (std::filesystem::path(path).parent_path() / image->scalar).string(), bytes, e;
  Pgm px;
  if (std::string why = read_text_file(img, bytes, InputLimits::kImageBytes); !why.empty())
    return error = path + ": image `" + image->scalar + "`: " + why, false;
  bool png = bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  if (!(png ? parse_png(bytes, px, e, InputLimits::kMapCells) : parse_pgm(bytes, px, e, InputLimits::kMapCells)))
    return error = path + ": image `" + image->scalar + "`: " + e, false;
  bytes = {};
  std::vector<std::vector<bool>> occ(static_cast<std::size_t>(px.height));
  for (std::size_t r = 0; r < occ.size(); ++r) {
    occ[r].resize(static_cast<std::size_t>(px.width));
    for (std::size_t c = 0; c < occ[r].size(); ++c) {
      double p = static_cast<double>(px.pixels[r * occ[r].size() + c]) / px.maxval;
      double occupancy = negate != 0 ? p : 1 - p;  // map_server: dark is occupied unless negated
      occ[r][c] = occupancy > occ_thresh;
    }
  }
  px = {};
  walls = grid_walls(occ, res, origin, InputLimits::kWalls);
  if (walls.size() > InputLimits::kWalls)
    return walls.clear(), error = path + ": image `" + image->scalar + "`: its occupied cells make more than the limit of " +
                                  std::to_string(InputLimits::kWalls) + " wall segments",
           false;
  return true;
}

bool parse_png(const std::string& bytes, Pgm& img, std::string& error, std::size_t max_cells) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  // The simplified API reports failures in png.message (no longjmp here).
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    error = std::string("not a PNG file libpng can read: ") + png.message;
    return false;
  }
  if (png.width == 0 || png.height == 0 || png.width > static_cast<png_uint_32>(InputLimits::kMapSide) ||
      png.height > static_cast<png_uint_32>(InputLimits::kMapSide) ||
      static_cast<std::size_t>(png.width) * png.height > max_cells) {
    error = "the image is " + std::to_string(png.width) + " x " + std::to_string(png.height) +
            " pixels, over the limit of " + std::to_string(InputLimits::kMapSide) + " a side and " +
            std::to_string(max_cells) + " in all";
    png_image_free(&png);
    return false;
  }
  png.format = PNG_FORMAT_GRAY;
  img.width = png.width, img.height = png.height, img.maxval = 255;
  img.pixels.assign(PNG_IMAGE_SIZE(png), 0);
  png_color white{255, 255, 255};
  if (!png_image_finish_read(&png, &white, img.pixels.data(), 0, nullptr)) {
    error = std::string("a broken PNG file: ") + png.message;
    img = {};
    png_image_free(&png);
    return false;
  }
  return true;
}

}  // namespace norm::sim
