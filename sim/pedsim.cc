#include "sim/pedsim.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "compiler/diag/printable.h"
#include "compiler/diag/suggest.h"
#include "sim/limits.h"
#include "sim/random.h"
#include "sim/text_file.h"
#include "sim/xml.h"

namespace norm::sim {
namespace {

using Element = XmlElement;

class Importer {
 public:
  Importer(const std::string& file, std::vector<std::string>& errors, std::vector<std::string>& warnings)
      : file_(file), errors_(errors), warnings_(warnings) {}

  bool quiet() const { return errors_.size() >= InputLimits::kErrors; }
  void error(const Element& e, const std::string& m) {
    if (quiet()) {  // enough: a broken file is fixed from its first errors
      if (errors_.size() == InputLimits::kErrors)
        errors_.push_back(file_ + ": error: more than " + std::to_string(InputLimits::kErrors) +
                          " errors; the rest are not shown");
      return;
    }
    errors_.push_back(printable(file_ + ":" + std::to_string(e.line) + ":" + std::to_string(e.col) + ": error: <" + e.name + ">: " + m, false));
  }
  void warning(const Element& e, const std::string& m) {
    if (warnings_.size() >= InputLimits::kErrors) {
      if (warnings_.size() == InputLimits::kErrors)
        warnings_.push_back(file_ + ": warning: more than " + std::to_string(InputLimits::kErrors) +
                            " warnings; the rest are not shown");
      return;
    }
    warnings_.push_back(printable(file_ + ":" + std::to_string(e.line) + ":" + std::to_string(e.col) + ": warning: <" + e.name + ">: " + m, false));
  }
  std::optional<double> num(const Element& e, const char* key, bool required = true, double def = 0) {
    const std::string* v = e.attr(key);
    if (!v) {
      if (required) error(e, std::string("attribute `") + key + "` is missing");
      return required ? std::nullopt : std::optional<double>(def);
    }
    char* end = nullptr;
    double d = std::strtod(v->c_str(), &end);
    if (v->empty() || *end || !std::isfinite(d)) {
      error(e, std::string("attribute `") + key + "`: `" + *v + "` is not a number");
      return std::nullopt;
    }
    if (std::fabs(d) > 1e6) {
      error(e, std::string("attribute `") + key + "`: " + *v + " is out of range (at most 1e6 m)");
      return std::nullopt;
    }
    return d;
  }

  std::optional<Scenario> run(const Element& root, const std::string& name) {
    Scenario s;
    s.name = name;
    if (root.name != "scenario") error(root, "the root element must be <scenario>");
    std::map<std::string, Waypoint> waypoints;
    std::map<std::string, std::size_t> queues;
    for (const Element& e : root.children) {
      if (e.name == "obstacle") {
        auto x1 = num(e, "x1"), y1 = num(e, "y1"), x2 = num(e, "x2"), y2 = num(e, "y2");
        if (x1 && y1 && x2 && y2) {
          if (*x1 == *x2 && *y1 == *y2) error(e, "the obstacle has no length");
          else s.world.walls.push_back({{*x1, *y1}, {*x2, *y2}});
        }
      } else if (e.name == "waypoint") {
        const std::string* id = e.attr("id");
        auto x = num(e, "x"), y = num(e, "y"), r = num(e, "r", false, 1.0), b = num(e, "b", false, 0);
        if (!id) error(e, "attribute `id` is missing");
        if (b && *b != 0) warning(e, "waypoint behaviour b=" + *e.attr("b") + " is not supported: treated as a simple waypoint");
        if (id && x && y && r) waypoints[*id] = {{*x, *y}, *r};
      } else if (e.name == "queue") {
        const std::string* id = e.attr("id");
        auto x = num(e, "x"), y = num(e, "y"), dir = num(e, "direction", false, 0);
        if (!id) error(e, "attribute `id` is missing");
        if (id && x && y && dir) {
          queues[*id] = s.queues.size();
          s.queues.push_back({*id, {*x, *y}, *dir * 3.141592653589793 / 180, 0.8, 8.0});
        }
      } else if (e.name == "agent") {
        agents_.push_back(&e);
        if (agents_.size() > InputLimits::kPeople) {
          error(e, "more than the limit of " + std::to_string(InputLimits::kPeople) + " <agent> elements");
          return std::nullopt;
        }
      } else if (e.name == "attraction" || e.name == "source") {
        warning(e, "not supported: ignored");
      } else {
        warning(e, "unknown element: ignored");
      }
    }
    if (s.world.walls.size() > InputLimits::kWalls) {
      error(root, "more than the limit of " + std::to_string(InputLimits::kWalls) + " obstacles");
      return std::nullopt;
    }
    if (!people_within_limit(root)) return std::nullopt;
    s.world.finish();
    Random rng(s.seed);
    std::vector<std::string> names;  // for "did you mean"
    for (const auto& [id, w] : waypoints) names.push_back(id);
    std::vector<std::string> qnames;
    for (const auto& [id, q] : queues) qnames.push_back(id);
    bool robot = false;
    for (const Element* e : agents_) {
      auto x = num(*e, "x"), y = num(*e, "y"), n = num(*e, "n", false, 1), dx = num(*e, "dx", false, 0),
           dy = num(*e, "dy", false, 0), type = num(*e, "type", false, 0);
      if (!x || !y || !n || !dx || !dy || !type) continue;
      if (*type == 2) {  // pedsim_ros: the robot
        s.robot.start = {*x, *y};
        robot = true;
        continue;
      }
      if (const std::string* f = e->attr("followed"); f && *f != "false") {
        followed(*e, *x, *y, *n, *f, waypoints, queues, s);
        continue;
      }
      if (*n < 1 || *n > 100000 || std::floor(*n) != *n) {
        error(*e, "attribute `n` must be a whole number of people (1 to 100000)");
        continue;
      }
      PedestrianSpec tmpl;
      for (const Element& c : e->children) {
        const std::string* id = c.attr("id");
        if (c.name == "addwaypoint") {
          if (!id) error(c, "attribute `id` is missing");
          else if (!waypoints.count(*id))
            error(c, "no waypoint `" + *id + "`" + (quiet() ? std::string() : did_you_mean(*id, names)));
          else tmpl.waypoints.push_back(waypoints[*id]);
        } else if (c.name == "addqueue") {
          if (!id) error(c, "attribute `id` is missing");
          else if (!queues.count(*id))
            error(c, "no queue `" + *id + "`" + (quiet() ? std::string() : did_you_mean(*id, qnames)));
          else tmpl.queue = *id;
        } else {
          warning(c, "unknown element in <agent>: ignored");
        }
      }
      for (int k = 0; k < static_cast<int>(*n); ++k) {
        PedestrianSpec p = tmpl;
        p.start = {*x + (rng.uniform() - 0.5) * *dx, *y + (rng.uniform() - 0.5) * *dy};
        if (!s.world.walls.empty() && s.world.field.clearance(p.start) < s.body_radius)
          warning(*e, "person " + std::to_string(k + 1) + " starts in a wall");
        s.pedestrians.push_back(p);
      }
    }
    if (!robot) s.robot.start = {0, 0};
    if (!errors_.empty()) return std::nullopt;
    return s;
  }

  // norm's own attribute: <agent followed="true" n="1"> is the person the
  // robot follows (Scenario::person), along its waypoints from (x, y), at
  // `speed` m/s (default PersonSpec's), joining its <addqueue> after the
  // last waypoint; `wait_for_robot` as the scenario key of that name.
  void followed(const Element& e, double x, double y, double n, const std::string& value,
                const std::map<std::string, Waypoint>& waypoints, const std::map<std::string, std::size_t>& queues,
                Scenario& s) {
    if (value != "true") return error(e, "attribute `followed` must be true or false, not `" + value + "`");
    if (n != 1) return error(e, "the followed person is one person: `n` must be 1");
    if (s.person.path.size() >= 2) return error(e, "a second followed person: the robot follows one");
    PersonSpec p;
    p.path.push_back({x, y});
    if (auto v = num(e, "speed", false, p.speed); v && (*v <= 0 || *v > 3))
      return error(e, "attribute `speed` must be above 0 and at most 3 m/s");
    else if (v)
      p.speed = *v;
    if (auto v = num(e, "wait_for_robot", false, 0); v && (*v < 0 || *v > 100))
      return error(e, "attribute `wait_for_robot` must be from 0 to 100 m");
    else if (v)
      p.wait_for_robot = *v;
    for (const Element& c : e.children) {
      const std::string* id = c.attr("id");
      if (c.name == "addwaypoint" && id && waypoints.count(*id)) p.path.push_back(waypoints.at(*id).at);
      else if (c.name == "addqueue" && id && queues.count(*id)) p.queue = *id;
      else error(c, c.name == "addwaypoint" || c.name == "addqueue"
                        ? "no " + c.name.substr(3) + " `" + (id ? *id : std::string()) + "`"
                        : "unknown element in <agent>");
    }
    if (p.path.size() < 2) return error(e, "the followed person needs an <addwaypoint> to walk to");
    s.person = std::move(p);
  }

  // The people the <agent> groups ask for, and their waypoints (each
  // person has the group's own copy), summed before any is made.
  bool people_within_limit(const Element& root) {
    double total = 0, waypoints = 0;
    for (const Element* e : agents_) {
      const std::string* n = e->attr("n");
      const std::string* type = e->attr("type");
      if (type && std::strtod(type->c_str(), nullptr) == 2) continue;  // the robot
      double k = n ? std::strtod(n->c_str(), nullptr) : 1;
      if (!(k >= 1 && k <= 1e15)) continue;  // refused with its place later
      total += std::floor(k);
      waypoints += std::floor(k) * static_cast<double>(e->children.size());
    }
    if (total > static_cast<double>(InputLimits::kPeople)) {
      error(root, "the <agent> groups ask for " + std::to_string(static_cast<long long>(total)) +
                      " people, over the limit of " + std::to_string(InputLimits::kPeople));
      return false;
    }
    if (waypoints > static_cast<double>(InputLimits::kPeopleWaypoints)) {
      error(root, "the <agent> groups give their people " + std::to_string(static_cast<long long>(waypoints)) +
                      " waypoints in all, over the limit of " + std::to_string(InputLimits::kPeopleWaypoints));
      return false;
    }
    return true;
  }

 private:
  std::string file_;
  std::vector<std::string>& errors_;
  std::vector<std::string>& warnings_;
  std::vector<const Element*> agents_;
};

}  // namespace

std::optional<Scenario> parse_pedsim(const std::string& file, const std::string& text, std::vector<std::string>& errors,
                                     std::vector<std::string>& warnings) {
  Element root;
  std::string error;
  int line = 0, col = 0;
  if (!parse_xml(text, root, error, line, col)) {
    errors.push_back(printable(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " + error, false));
    return std::nullopt;
  }
  std::string name = file;
  std::size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  return Importer(file, errors, warnings).run(root, name);
}

std::optional<Scenario> load_pedsim(const std::string& path, std::vector<std::string>& errors,
                                    std::vector<std::string>& warnings) {
  std::string text;
  if (std::string why = read_text_file(path, text); !why.empty()) {
    errors.push_back(path + ": error: " + why);
    return std::nullopt;
  }
  std::optional<Scenario> s = parse_pedsim(path, text, errors, warnings);
  if (s) s->sources = {path};
  return s;
}

}  // namespace norm::sim
