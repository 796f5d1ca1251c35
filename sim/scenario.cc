#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unordered_set>

#include "compiler/diag/printable.h"
#include "compiler/diag/suggest.h"
#include "sim/limits.h"
#include "sim/occupancy.h"
#include "sim/text_file.h"
#include "sim/yaml.h"

namespace norm::sim {
namespace {

std::string fmt_num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string fmt_point(Vec2 p) { return "(" + fmt_num(p.x) + ", " + fmt_num(p.y) + ")"; }

// Reads typed values out of the YAML tree, collecting errors.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string>& errors) : file_(std::move(file)), errors_(errors) {}

  void error(const YamlNode& n, const std::string& path, const std::string& msg) {
    error_at(n.line, n.col, path, msg);
  }
  void error_at(int line, int col, const std::string& path, const std::string& msg) {
    if (quiet()) {  // enough: a broken file is fixed from its first errors
      if (errors_.size() == InputLimits::kErrors)
        errors_.push_back(file_ + ": error: more than " + std::to_string(InputLimits::kErrors) +
                          " errors; the rest are not shown");
      return;
    }
    // printable: the message may quote the file's text (an unknown key)
    errors_.push_back(printable(file_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " +
                                (path.empty() ? "" : path + ": ") + msg, false));
  }
  bool ok() const { return errors_.empty(); }
  // Whether further errors are no longer shown (so a caller can skip
  // working out a "did you mean").
  bool quiet() const { return errors_.size() >= InputLimits::kErrors; }
  std::vector<std::string>& errors() { return errors_; }

  // A mapping with only the given keys; the required ones must be there.
  bool mapping(const YamlNode& n, const std::string& path, const std::vector<std::string>& keys,
               const std::vector<std::string>& required = {}) {
    if (n.kind != YamlNode::Kind::Mapping) {
      error(n, path, "expected a mapping (key: value lines)");
      return false;
    }
    for (std::size_t i = 0; i < n.members.size(); ++i) {
      const std::string& k = n.members[i].first;
      if (std::find(keys.begin(), keys.end(), k) == keys.end())
        error_at(n.key_marks[i].first, n.key_marks[i].second, join(path, k), "unknown key" + did_you_mean(k, keys));
    }
    for (const std::string& r : required)
      if (!find(n, r)) error(n, path, "`" + r + "` is missing");
    return true;
  }
  static const YamlNode* find(const YamlNode& n, const std::string& key) {
    for (const auto& [k, v] : n.members)
      if (k == key) return &v;
    return nullptr;
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

  std::optional<double> number(const YamlNode& n, const std::string& path, double lo, double hi,
                               const char* unit = "") {
    if (n.kind != YamlNode::Kind::Scalar || n.quoted) {
      error(n, path, "expected a number");
      return std::nullopt;
    }
    char* end = nullptr;
    double v = std::strtod(n.scalar.c_str(), &end);
    if (n.scalar.empty() || *end != '\0' || !std::isfinite(v)) {
      error(n, path, "`" + n.scalar + "` is not a number");
      return std::nullopt;
    }
    if (v < lo || v > hi) {
      error(n, path, fmt_num(v) + unit + " is out of range [" + fmt_num(lo) + ", " + fmt_num(hi) + "]" + unit);
      return std::nullopt;
    }
    return v;
  }
  void number_into(const YamlNode& map, const std::string& path, const char* key, double& out, double lo, double hi,
                   const char* unit = "") {
    if (const YamlNode* n = find(map, key))
      if (auto v = number(*n, join(path, key), lo, hi, unit)) out = *v;
  }
  std::optional<std::string> text(const YamlNode& n, const std::string& path) {
    if (n.kind != YamlNode::Kind::Scalar || n.scalar.empty()) {
      error(n, path, "expected a name");
      return std::nullopt;
    }
    return n.scalar;
  }
  std::optional<bool> boolean(const YamlNode& n, const std::string& path) {
    if (n.kind == YamlNode::Kind::Scalar && !n.quoted && (n.scalar == "true" || n.scalar == "false"))
      return n.scalar == "true";
    error(n, path, "expected true or false");
    return std::nullopt;
  }
  // [x, y, ...] of exactly `count` numbers.
  std::optional<std::vector<double>> tuple(const YamlNode& n, const std::string& path, std::size_t count,
                                           const char* what) {
    if (n.kind != YamlNode::Kind::Sequence || n.items.size() != count) {
      error(n, path, std::string("expected ") + what);
      return std::nullopt;
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
      auto v = number(n.items[i], index(path, i), -1e6, 1e6);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  }
  std::optional<Vec2> point(const YamlNode& n, const std::string& path) {
    auto t = tuple(n, path, 2, "a point [x, y] in metres");
    if (!t) return std::nullopt;
    return Vec2{(*t)[0], (*t)[1]};
  }
  const YamlNode* sequence(const YamlNode& map, const std::string& path, const char* key) {
    const YamlNode* n = find(map, key);
    if (!n) return nullptr;
    if (n->kind != YamlNode::Kind::Sequence) {
      error(*n, join(path, key), "expected a list");
      return nullptr;
    }
    return n;
  }

 private:
  std::string file_;
  std::vector<std::string>& errors_;
};

class ScenarioReader {
 public:
  ScenarioReader(Reader& r, Scenario& s) : r_(r), s_(s) {}

  // `dir`: the scenario file's folder, for `map: FILE`.
  void read(const YamlNode& root, const std::string& dir) {
    const YamlNode* map = Reader::find(root, "map");
    r_.mapping(root, "",
               {"name", "map", "occupancy", "duration", "time_step", "seed", "body_radius", "walls", "regions", "queues",
                "robot", "person", "pedestrians"},
               map || Reader::find(root, "occupancy") ? std::vector<std::string>{"name", "robot", "person"}
                                                      : std::vector<std::string>{"name", "walls", "robot", "person"});
    // A ROS map_server map: its occupied cells become walls.
    if (const YamlNode* occ = Reader::find(root, "occupancy"))
      if (auto f = r_.text(*occ, "occupancy")) {
        std::vector<Segment> ws;
        std::string error;
        s_.sources.push_back((std::filesystem::path(dir) / *f).string());
        if (load_ros_map(s_.sources.back(), ws, error))
          s_.world.walls.insert(s_.world.walls.end(), ws.begin(), ws.end());
        else
          r_.error(*occ, "occupancy", error);
      }
    // A shared map (walls, regions, queues) in a file of its own.
    std::optional<Reader> map_reader;
    YamlNode map_root;
    if (map) {
      if (auto f = r_.text(*map, "map")) {
        std::string path = (std::filesystem::path(dir) / *f).string(), text;
        YamlError error;
        if (std::string why = read_text_file(path, text); !why.empty())
          r_.error(*map, "map", "`" + path + "`: " + why);
        else if (!parse_yaml(text, map_root, error))
          r_.errors().push_back(path + ":" + std::to_string(error.line) + ":" + std::to_string(error.col) +
                                ": error: " + error.message);
        else map_reader.emplace(path, r_.errors()), s_.sources.push_back(path);
      }
    }
    std::optional<ScenarioReader> mr;
    if (map_reader) {
      mr.emplace(*map_reader, s_);
      map_reader->mapping(map_root, "", {"walls", "regions", "queues"}, {"walls"});
      mr->walls(map_root);
    }
    if (const YamlNode* n = Reader::find(root, "name"))
      if (auto t = r_.text(*n, "name")) {
        // it names files and table rows, and goes into one-line records
        if (std::any_of(t->begin(), t->end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
          r_.error(*n, "name", "the name must not hold control characters (a newline, a tab, ...)");
        s_.name = *t;
      }
    r_.number_into(root, "", "duration", s_.duration, 1, 24 * 3600, " s");
    r_.number_into(root, "", "time_step", s_.time_step, 0.001, 1, " s");
    r_.number_into(root, "", "body_radius", s_.body_radius, 0.05, 1, " m");
    if (const YamlNode* n = Reader::find(root, "seed"))
      if (auto v = r_.number(*n, "seed", 0, 9.0e15)) s_.seed = static_cast<std::uint64_t>(*v);
    walls(root);
    if (s_.world.walls.size() > InputLimits::kWalls) {  // before the distance field is built over them
      const YamlNode* at = Reader::find(root, "walls");
      r_.error(at ? *at : root, "walls", "the scenario has " + std::to_string(s_.world.walls.size()) +
                                  " wall segments, over the limit of " + std::to_string(InputLimits::kWalls));
      s_.world.walls.clear();
    }
    s_.world.finish();
    if (mr) {
      mr->regions(map_root);
      mr->queues(map_root);
    }
    regions(root);
    queues(root);
    robot(root);
    person(root);
    pedestrians(root);
  }

 private:
  // A point people stand on must be clear of the walls.
  void clear_of_walls(const YamlNode& n, const std::string& path, Vec2 p, double need) {
    double c = s_.world.field.clearance(p);
    if (c < need)
      r_.error(n, path, fmt_point(p) + " is inside a wall: " + fmt_num(std::round(c * 100) / 100) +
                            " m from it, a body needs " + fmt_num(need) + " m");
  }

  void walls(const YamlNode& root) {
    const YamlNode* ws = r_.sequence(root, "", "walls");
    if (!ws) return;
    for (std::size_t i = 0; i < ws->items.size(); ++i) {
      std::string path = Reader::index("walls", i);
      auto t = r_.tuple(ws->items[i], path, 4, "a wall [x1, y1, x2, y2] in metres");
      if (!t) continue;
      Segment s{{(*t)[0], (*t)[1]}, {(*t)[2], (*t)[3]}};
      if (s.a == s.b) {
        r_.error(ws->items[i], path, "the wall has no length");
        continue;
      }
      s_.world.walls.push_back(s);
    }
  }

  void regions(const YamlNode& root) {
    const YamlNode* rs = r_.sequence(root, "", "regions");
    if (!rs) return;
    std::vector<std::string> topologies;
    for (Topology t : {Topology::Open, Topology::Corridor, Topology::NearingIntersection, Topology::OnIntersection})
      topologies.emplace_back(topology_name(t));
    for (std::size_t i = 0; i < rs->items.size(); ++i) {
      const YamlNode& n = rs->items[i];
      std::string path = Reader::index("regions", i);
      if (!r_.mapping(n, path, {"name", "topology", "polygon"}, {"name", "topology", "polygon"})) continue;
      Region reg;
      if (const YamlNode* v = Reader::find(n, "name"))
        if (auto t = r_.text(*v, path + ".name")) reg.name = *t;
      if (const YamlNode* v = Reader::find(n, "topology")) {
        auto t = r_.text(*v, path + ".topology");
        auto topo = t ? topology_from_name(*t) : std::nullopt;
        if (t && !topo) {
          std::string all;
          for (const std::string& s : topologies) all += (all.empty() ? "" : ", ") + s;
          r_.error(*v, path + ".topology", "`" + *t + "` is not a topology (" + all + ")" + did_you_mean(*t, topologies));
        }
        if (topo) reg.topology = *topo;
      }
      if (const YamlNode* v = r_.sequence(n, path, "polygon")) {
        bool good = true;
        for (std::size_t k = 0; k < v->items.size(); ++k) {
          auto p = r_.point(v->items[k], Reader::index(path + ".polygon", k));
          if (p) reg.polygon.push_back(*p);
          else good = false;
        }
        if (good) {
          std::string why = check_simple(reg.polygon);
          if (!why.empty()) r_.error(*v, path + ".polygon", "not a simple polygon: " + why);
        }
      }
      s_.world.regions.push_back(std::move(reg));
    }
  }

  void queues(const YamlNode& root) {
    const YamlNode* qs = r_.sequence(root, "", "queues");
    if (!qs) return;
    for (std::size_t i = 0; i < qs->items.size(); ++i) {
      const YamlNode& n = qs->items[i];
      std::string path = Reader::index("queues", i);
      if (!r_.mapping(n, path, {"name", "head", "direction", "spacing", "service_time"}, {"name", "head"})) continue;
      QueueSpec q;
      if (const YamlNode* v = Reader::find(n, "name"))
        if (auto t = r_.text(*v, path + ".name")) q.name = *t;
      if (const YamlNode* v = Reader::find(n, "head"))
        if (auto p = r_.point(*v, path + ".head")) {
          q.head = *p;
          clear_of_walls(*v, path + ".head", q.head, s_.body_radius);
        }
      double deg = 0;
      r_.number_into(n, path, "direction", deg, -360, 360, " deg");
      q.direction = deg * std::numbers::pi / 180;
      r_.number_into(n, path, "spacing", q.spacing, 0.3, 5, " m");
      r_.number_into(n, path, "service_time", q.service_time, 0, 3600, " s");
      s_.queues.push_back(q);
    }
  }

  void robot(const YamlNode& root) {
    const YamlNode* n = Reader::find(root, "robot");
    if (!n || !r_.mapping(*n, "robot",
                          {"start", "heading", "max_speed", "radius", "max_reverse", "max_omega",
                           "accel", "decel", "alpha"},
                          {"start"}))
      return;
    RobotLimits& l = s_.robot.limits;
    r_.number_into(*n, "robot", "max_speed", l.max_speed, 0.05, 3, " m/s");
    r_.number_into(*n, "robot", "radius", l.radius, 0.05, 2, " m");
    r_.number_into(*n, "robot", "max_reverse", l.max_reverse, 0, 3, " m/s");
    r_.number_into(*n, "robot", "max_omega", l.max_omega, 0.1, 10, " rad/s");
    r_.number_into(*n, "robot", "accel", l.accel, 0.05, 10, " m/s^2");
    r_.number_into(*n, "robot", "decel", l.decel, 0.05, 20, " m/s^2");
    r_.number_into(*n, "robot", "alpha", l.alpha, 0.1, 20, " rad/s^2");
    double deg = 0;
    r_.number_into(*n, "robot", "heading", deg, -360, 360, " deg");
    s_.robot.heading = deg * std::numbers::pi / 180;
    if (const YamlNode* v = Reader::find(*n, "start"))
      if (auto p = r_.point(*v, "robot.start")) {
        s_.robot.start = *p;
        clear_of_walls(*v, "robot.start", *p, s_.robot.limits.radius);
      }
  }

  void person(const YamlNode& root) {
    const YamlNode* n = Reader::find(root, "person");
    if (!n || !r_.mapping(*n, "person", {"path", "speed", "queue", "queue_after", "wait_for_robot"}, {"path"})) return;
    r_.number_into(*n, "person", "speed", s_.person.speed, 0.05, 3, " m/s");
    r_.number_into(*n, "person", "wait_for_robot", s_.person.wait_for_robot, 0, 100, " m");
    queue_ref(*n, "person", s_.person.queue);
    double qa = -1;
    r_.number_into(*n, "person", "queue_after", qa, -1, 1e6);
    s_.person.queue_after = static_cast<int>(qa);
    const YamlNode* path = r_.sequence(*n, "person", "path");
    if (!path) return;
    for (std::size_t k = 0; k < path->items.size(); ++k) {
      std::string p = Reader::index("person.path", k);
      if (auto pt = r_.point(path->items[k], p)) {
        clear_of_walls(path->items[k], p, *pt, s_.body_radius);
        if (!s_.person.path.empty() && s_.world.blocked(s_.person.path.back(), *pt))
          r_.error(path->items[k], p, "the way from the previous point to " + fmt_point(*pt) + " crosses a wall");
        s_.person.path.push_back(*pt);
      }
    }
    if (path->items.size() < 2) r_.error(*path, "person.path", "the path needs at least two points");
    if (s_.person.queue_after >= static_cast<int>(path->items.size()))
      r_.error(*Reader::find(*n, "queue_after"), "person.queue_after", "the path has no point " + std::to_string(s_.person.queue_after));
  }

  void pedestrians(const YamlNode& root) {
    const YamlNode* ps = r_.sequence(root, "", "pedestrians");
    if (!ps) return;
    if (ps->items.size() > InputLimits::kPeople)
      return r_.error(*ps, "pedestrians", "more than the limit of " + std::to_string(InputLimits::kPeople) + " people");
    for (std::size_t i = 0; i < ps->items.size(); ++i) {
      const YamlNode& n = ps->items[i];
      std::string path = Reader::index("pedestrians", i);
      if (!r_.mapping(n, path, {"start", "waypoints", "speed", "group", "standing", "queue", "queue_after", "loop"},
                      {"start"}))
        continue;
      PedestrianSpec p;
      if (const YamlNode* v = Reader::find(n, "start"))
        if (auto pt = r_.point(*v, path + ".start")) {
          p.start = *pt;
          clear_of_walls(*v, path + ".start", *pt, s_.body_radius);
        }
      r_.number_into(n, path, "speed", p.speed, 0, 3, " m/s");
      double group = -1;
      r_.number_into(n, path, "group", group, -1, 1e6);
      p.group = static_cast<int>(group);
      if (const YamlNode* v = Reader::find(n, "standing"))
        if (auto b = r_.boolean(*v, path + ".standing")) p.standing = *b;
      queue_ref(n, path, p.queue);
      double qa = -1;
      r_.number_into(n, path, "queue_after", qa, -1, 1e6);
      p.queue_after = static_cast<int>(qa);
      if (const YamlNode* v = Reader::find(n, "loop"))
        if (auto b = r_.boolean(*v, path + ".loop")) p.loop = *b;
      if (const YamlNode* ws = r_.sequence(n, path, "waypoints"))
        for (std::size_t k = 0; k < ws->items.size(); ++k) {
          std::string wp = Reader::index(path + ".waypoints", k);
          if (auto pt = r_.point(ws->items[k], wp)) {
            clear_of_walls(ws->items[k], wp, *pt, s_.body_radius);
            p.waypoints.push_back({*pt, 0.5});
          }
        }
      s_.pedestrians.push_back(std::move(p));
    }
  }

  // `queue: NAME`, which must name a queue of the scenario.
  void queue_ref(const YamlNode& map, const std::string& path, std::string& out) {
    const YamlNode* v = Reader::find(map, "queue");
    if (!v) return;
    auto q = r_.text(*v, path + ".queue");
    if (!q) return;
    if (queue_names_.size() != s_.queues.size()) {  // the names once, not once a person
      queue_names_.clear();
      for (const QueueSpec& qs : s_.queues) queue_names_.push_back(qs.name);
      known_queues_ = {queue_names_.begin(), queue_names_.end()};
    }
    if (!known_queues_.count(*q))
      r_.error(*v, path + ".queue",
               "no queue named `" + *q + "`" + (r_.quiet() ? std::string() : did_you_mean(*q, queue_names_)));
    out = *q;
  }

  Reader& r_;
  Scenario& s_;
  std::vector<std::string> queue_names_;
  std::unordered_set<std::string> known_queues_;
};

}  // namespace

std::optional<Scenario> parse_scenario(const std::string& file, const std::string& text,
                                       std::vector<std::string>& errors) {
  YamlNode root;
  YamlError error;
  if (!parse_yaml(text, root, error)) {
    errors.push_back(file + ":" + std::to_string(error.line) + ":" + std::to_string(error.col) + ": error: " +
                     error.message);
    return std::nullopt;
  }
  Reader r(file, errors);
  Scenario s;
  ScenarioReader(r, s).read(root, std::filesystem::path(file).parent_path().string());
  if (!r.ok()) return std::nullopt;
  return s;
}

std::optional<Scenario> load_scenario(const std::string& path, std::vector<std::string>& errors) {
  std::string text;
  if (std::string why = read_text_file(path, text); !why.empty()) {
    errors.push_back(path + ": error: " + why);
    return std::nullopt;
  }
  std::optional<Scenario> s = parse_scenario(path, text, errors);
  if (s) s->sources.insert(s->sources.begin(), path);
  return s;
}

}  // namespace norm::sim
