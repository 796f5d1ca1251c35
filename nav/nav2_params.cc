#include "nav/nav2_params.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>

#include "compiler/diag/printable.h"
#include "compiler/diag/suggest.h"
#include "sim/limits.h"
#include "sim/text_file.h"
#include "sim/yaml.h"

namespace norm::nav {
namespace {

using sim::YamlNode;

const char* const kMppiPlugin = "nav2_mppi_controller::MPPIController";

// Keys that change nothing here, with the reason given in the warning.
const std::map<std::string, std::string>& no_effect() {
  static const std::map<std::string, std::string> m = {
      {"use_sim_time", "the simulator has one clock"},
      {"visualize", "no visualization"},
      {"publish_optimal_trajectory", "no visualization"},
      {"TrajectoryVisualizer", "no visualization"},
      {"transform_tolerance", "no transforms: the simulator's poses are exact"},
      {"prune_distance", "the whole plan is used"},
      {"enforce_path_inversion", "plans have no cusps here"},
      {"inversion_xy_tolerance", "plans have no cusps here"},
      {"inversion_yaw_tolerance", "plans have no cusps here"},
      {"regenerate_noises", "noise is drawn every cycle"},
      {"retry_attempt_limit", "a cycle does not fail"},
      {"reset_period", "the sequence is kept between cycles"},
      {"vy_std", "DiffDrive has no lateral motion"},
      {"vx_max", "the robot's limits come from the scenario (robot: max_speed)"},
      {"vx_min", "the robot's limits come from the scenario (robot: max_reverse)"},
      {"vy_max", "DiffDrive has no lateral motion"},
      {"wz_max", "the robot's limits come from the scenario (robot: max_omega)"},
      {"ax_max", "the robot's limits come from the scenario (robot: max_accel)"},
      {"ax_min", "the robot's limits come from the scenario (robot: max_decel)"},
      {"ay_max", "DiffDrive has no lateral motion"},
      {"ay_min", "DiffDrive has no lateral motion"},
      {"az_max", "the robot's limits come from the scenario (robot: max_alpha)"},
      {"max_velocity", "the robot's limits come from the scenario (robot: max_speed, max_omega)"},
      {"min_velocity", "the robot's limits come from the scenario (robot: max_reverse, max_omega)"},
      {"feedback", "the smoother starts from the base's speed when it is over 0.15 m/s away (neither loop)"},
      {"velocity_timeout", "commands come every cycle"},
      {"deadband_velocity", "no deadband"},
      {"scale_velocities", "each axis is limited on its own"},
      {"odom_topic", "no topics"},
      {"odom_duration", "the base's speed is exact"},
      {"use_realtime_priority", "one process"},
      {"enable_stamped_cmd_vel", "no topics"},
      {"min_x_velocity_threshold", "no odometry noise"},
      {"min_y_velocity_threshold", "no odometry noise"},
      {"min_theta_velocity_threshold", "no odometry noise"},
      {"failure_tolerance", "a cycle does not fail"},
      {"progress_checker_plugins", "the run ends on the experiment's own rule"},
      {"progress_checker_plugin", "the run ends on the experiment's own rule"},
      {"goal_checker_plugins", "the run ends on the experiment's own rule"},
      {"progress_checker", "the run ends on the experiment's own rule"},
      {"general_goal_checker", "the run ends on the experiment's own rule"},
      {"stopped_goal_checker", "the run ends on the experiment's own rule"},
      {"precise_goal_checker", "the run ends on the experiment's own rule"},
      {"odom_smoother", "the base's speed is exact"},
      {"threshold_to_consider", "this critic is on everywhere (docs/navigation.md)"},
      {"offset_from_furthest", "the target is `lookahead_speed` times the horizon along the plan"},
      {"max_path_occupancy_ratio", "people are scored by the social critic, not by path occupancy"},
      {"use_path_orientations", "the plan's headings are those of its segments"},
      {"mode", "one mode: toward the target"},
      {"forward_preference", "the preference for forward motion is PreferForwardCritic's"},
      {"critical_weight", "walls cost by their distance alone"},
      {"inflation_radius", "walls cost within obstacle_margin of the robot's radius"},
      {"cost_scaling_factor", "walls cost linearly within obstacle_margin"},
      {"consider_footprint", "the robot is a circle of the scenario's radius"},
      {"near_goal_distance", "walls cost the same near the goal"},
      {"near_collision_cost", "walls cost by their distance alone"},
      {"inflation_layer_name", "walls come from the distance field, not a costmap layer"},
      {"collision_margin_distance", "walls cost within obstacle_margin of the robot's radius"},
  };
  return m;
}

class Reader {
 public:
  Reader(std::string file, std::vector<std::string>& errors, std::vector<std::string>& warnings)
      : file_(std::move(file)), errors_(errors), warnings_(warnings) {}

  bool run(const YamlNode& root, NavParams& p) {
    p_ = &p;
    if (!mapping(root, "the file")) return false;
    for (std::size_t i = 0; i < root.members.size(); ++i) {
      const auto& [key, node] = root.members[i];
      if (key == "controller_server") section(node, key, [&](const YamlNode& n) { controller_server(n); });
      else if (key == "velocity_smoother") section(node, key, [&](const YamlNode& n) { smoother(n); });
      else warn_at(root, i, "`" + key + "`: not read here (norm reads controller_server and velocity_smoother)");
    }
    finish();
    return errors_.size() == errors_before_;
  }

 private:
  using Handler = std::function<void(const YamlNode&)>;

  void message(std::vector<std::string>& to, int line, int col, const char* kind, const std::string& m) {
    if (to.size() >= sim::InputLimits::kErrors) return;
    to.push_back(printable(file_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + kind + ": " + m,
                           false));
  }
  void error(const YamlNode& n, const std::string& m) { message(errors_, n.line, n.col, "error", m); }
  void warn_at(const YamlNode& map, std::size_t i, const std::string& m) {
    message(warnings_, map.key_marks[i].first, map.key_marks[i].second, "warning", m);
  }
  void error_at(const YamlNode& map, std::size_t i, const std::string& m) {
    message(errors_, map.key_marks[i].first, map.key_marks[i].second, "error", m);
  }

  bool mapping(const YamlNode& n, const std::string& what) {
    if (n.kind == YamlNode::Kind::Mapping) return true;
    error(n, what + " must be a mapping");
    return false;
  }

  // `key: {ros__parameters: {...}}`, as every Nav2 node's block is.
  void section(const YamlNode& n, const std::string& key, const Handler& body) {
    if (!mapping(n, "`" + key + "`")) return;
    bool found = false;
    for (std::size_t i = 0; i < n.members.size(); ++i) {
      if (n.members[i].first == "ros__parameters") {
        found = true;
        if (mapping(n.members[i].second, key + ".ros__parameters")) body(n.members[i].second);
      } else {
        error_at(n, i, "`" + key + "." + n.members[i].first + "`: a node's parameters are under ros__parameters");
      }
    }
    if (!found) error(n, "`" + key + "` has no ros__parameters");
  }

  bool number(const YamlNode& n, const std::string& what, double lo, double hi, double& out) {
    char* end = nullptr;
    double d = n.kind == YamlNode::Kind::Scalar && !n.quoted ? std::strtod(n.scalar.c_str(), &end) : std::nan("");
    if (n.kind != YamlNode::Kind::Scalar || n.quoted || n.scalar.empty() || *end || !std::isfinite(d)) {
      error(n, what + ": expected a number");
      return false;
    }
    if (d < lo || d > hi) {
      error(n, what + ": " + n.scalar + " is out of range [" + fmt(lo) + ", " + fmt(hi) + "]");
      return false;
    }
    out = d;
    return true;
  }
  static std::string fmt(double d) {
    std::string s = std::to_string(d);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  bool integer(const YamlNode& n, const std::string& what, int lo, int hi, int& out) {
    double d = 0;
    if (!number(n, what, lo, hi, d)) return false;
    if (d != std::floor(d)) {
      error(n, what + ": expected a whole number");
      return false;
    }
    out = static_cast<int>(d);
    return true;
  }
  bool boolean(const YamlNode& n, const std::string& what, bool& out) {
    static const std::set<std::string> yes = {"true", "True", "TRUE"}, no = {"false", "False", "FALSE"};
    if (n.kind == YamlNode::Kind::Scalar && !n.quoted && (yes.count(n.scalar) || no.count(n.scalar))) {
      out = yes.count(n.scalar) > 0;
      return true;
    }
    error(n, what + ": expected true or false");
    return false;
  }
  bool text(const YamlNode& n, const std::string& what, std::string& out) {
    if (n.kind != YamlNode::Kind::Scalar) {
      error(n, what + ": expected a name");
      return false;
    }
    out = n.scalar;
    return true;
  }
  bool names(const YamlNode& n, const std::string& what, std::vector<std::string>& out) {
    if (n.kind != YamlNode::Kind::Sequence) {
      error(n, what + ": expected a list of names");
      return false;
    }
    for (const YamlNode& item : n.items)
      if (std::string s; text(item, what, s)) out.push_back(s);
    return true;
  }
  bool triple(const YamlNode& n, const std::string& what, double sign, double out[3]) {
    if (n.kind != YamlNode::Kind::Sequence || n.items.size() != 3) {
      error(n, what + ": expected [x, y, theta]");
      return false;
    }
    bool ok = true;
    for (int i = 0; i < 3; ++i) ok = number(n.items[static_cast<std::size_t>(i)], what, -1e3, 1e3, out[i]) && ok;
    for (int i = 0; i < 3 && ok; ++i) out[i] *= sign;
    return ok;
  }

  // One mapping's keys: each handled, or without effect (a warning), or
  // unknown (an error with the nearest known name).
  void keys(const YamlNode& map, const std::string& where, const std::map<std::string, Handler>& handlers) {
    std::vector<std::string> known;
    for (const auto& [k, h] : handlers) known.push_back(k);
    for (std::size_t i = 0; i < map.members.size(); ++i) {
      const auto& [key, node] = map.members[i];
      if (auto h = handlers.find(key); h != handlers.end()) h->second(node);
      else if (auto w = no_effect().find(key); w != no_effect().end())
        warn_at(map, i, "`" + where + "." + key + "` has no effect here: " + w->second);
      else error_at(map, i, "`" + where + "`: unknown key `" + key + "`" + norm::did_you_mean(key, known));
    }
  }

  void controller_server(const YamlNode& n) {
    std::vector<std::string> controllers = {"FollowPath"};
    const YamlNode* plugins = nullptr;
    std::map<std::string, Handler> h = {
        {"controller_frequency",
         [&](const YamlNode& v) { rate_given_ = number(v, "controller_frequency", 1, 1000, p_->control_rate); }},
        {"controller_plugins", [&](const YamlNode& v) {
           plugins = &v;
           controllers.clear();
           names(v, "controller_plugins", controllers);
         }}};
    // The controllers' blocks are read after the list that names them.
    for (const auto& m : n.members)
      if (m.first == "controller_plugins") h.at("controller_plugins")(m.second);
    if (controllers.size() != 1)
      error(plugins ? *plugins : n, "controller_plugins: norm runs one controller, not " +
                                        std::to_string(controllers.size()));
    for (const std::string& c : controllers) h[c] = [this, c](const YamlNode& v) { controller(v, c); };
    h["controller_plugins"] = [](const YamlNode&) {};
    keys(n, "controller_server", h);
    bool found = false;
    for (const auto& m : n.members) found = found || (!controllers.empty() && m.first == controllers[0]);
    if (!found && !controllers.empty()) error(n, "controller_server has no `" + controllers[0] + "` block");
  }

  void controller(const YamlNode& n, const std::string& name) {
    if (!mapping(n, "`" + name + "`")) return;
    MppiConfig& m = p_->mppi;
    std::string plugin;
    std::map<std::string, Handler> h = {
        {"plugin", [&](const YamlNode& v) { text(v, name + ".plugin", plugin); }},
        {"time_steps", [&](const YamlNode& v) { integer(v, name + ".time_steps", 2, 1000, m.steps); }},
        {"model_dt", [&](const YamlNode& v) { dt_given_ = number(v, name + ".model_dt", 1e-3, 1, model_dt_); dt_node_ = &v; }},
        {"batch_size", [&](const YamlNode& v) { integer(v, name + ".batch_size", 16, 100000, m.samples); }},
        {"vx_std", [&](const YamlNode& v) { number(v, name + ".vx_std", 0, 5, m.v_std); }},
        {"wz_std", [&](const YamlNode& v) { number(v, name + ".wz_std", 0, 10, m.w_std); }},
        {"temperature", [&](const YamlNode& v) { number(v, name + ".temperature", 1e-6, 1e6, m.temperature); }},
        {"gamma", [&](const YamlNode& v) { number(v, name + ".gamma", 0, 1e6, m.gamma); }},
        {"gentle_below",  // norm's own: m/s, 0 = off
         [&](const YamlNode& v) { number(v, name + ".gentle_below", 0, 10, m.gentle_below); }},
        {"noise_correlation",  // norm's own: Nav2's noise is white (0)
         [&](const YamlNode& v) { number(v, name + ".noise_correlation", 0, 0.999, m.noise_correlation); }},
        {"iteration_count", [&](const YamlNode& v) {
           int k = 1;
           if (integer(v, name + ".iteration_count", 1, 100, k) && k != 1)
             error(v, name + ".iteration_count: this MPPI runs one iteration a cycle, not " + std::to_string(k));
         }},
        {"motion_model", [&](const YamlNode& v) {
           std::string mm;
           if (text(v, name + ".motion_model", mm) && mm != "DiffDrive")
             error(v, name + ".motion_model: the robot is DiffDrive, not " + mm);
         }},
        {"critics", [&](const YamlNode& v) {
           critics_given_ = true;
           critics_node_ = &v;
           names(v, name + ".critics", critics_);
         }}};
    for (const char* c : {"ConstraintCritic", "CostCritic", "ObstaclesCritic", "GoalCritic", "PathFollowCritic",
                          "GoalAngleCritic", "PathAlignCritic", "PathAngleCritic", "PreferForwardCritic",
                          "SocialCritic", "AccelerationCritic", "TwirlingCritic", "VelocityDeadbandCritic"})
      h[c] = [this, c, name](const YamlNode& v) { critic(v, name + "." + c, c); };
    keys(n, name, h);
    if (plugin.empty()) error(n, "`" + name + "` has no plugin (" + kMppiPlugin + ")");
    else if (plugin != kMppiPlugin) error(n, name + ".plugin: this navigator is " + std::string(kMppiPlugin) + ", not " + plugin);
  }

  struct CriticBlock {
    bool enabled = true;
    double weight = std::nan("");
  };

  // A critic's block: the keys every critic has, then its own.
  void critic(const YamlNode& n, const std::string& where, const std::string& kind) {
    if (!mapping(n, "`" + where + "`")) return;
    CriticParams& c = p_->mppi.critics;
    CriticBlock& b = blocks_[kind];
    blocks_node_[kind] = &n;
    auto num = [&](const char* key, double lo, double hi, double& out) {
      return [this, where, key, lo, hi, &out](const YamlNode& v) { number(v, where + "." + key, lo, hi, out); };
    };
    auto stride = [&](int& out) {
      return [this, where, &out](const YamlNode& v) { integer(v, where + ".trajectory_point_step", 1, 100, out); };
    };
    std::map<std::string, Handler> h = {
        {"enabled", [&](const YamlNode& v) { boolean(v, where + ".enabled", b.enabled); }},
        {"cost_weight", [&](const YamlNode& v) { number(v, where + ".cost_weight", 0, 1e6, b.weight); }},
        {"cost_power", [&](const YamlNode& v) {
           int k = 1;
           if (integer(v, where + ".cost_power", 1, 10, k) && k != 1)
             error(v, where + ".cost_power: the critics here are linear in their measure (1), not " + std::to_string(k));
         }}};
    if (kind == "GoalCritic" || kind == "PathFollowCritic")
      h["lookahead_speed"] = num("lookahead_speed", 0.05, 10, c.lookahead_speed);
    if (kind == "GoalAngleCritic") h["threshold_to_consider"] = num("threshold_to_consider", 0, 100, c.goal_angle_within);
    if (kind == "PathAlignCritic") h["trajectory_point_step"] = stride(c.path_stride);
    if (kind == "PathAngleCritic") h["max_angle_to_furthest"] = num("max_angle_to_furthest", 0, 3.2, c.path_angle_from);
    if (kind == "ObstaclesCritic") {
      h["repulsion_weight"] = [&](const YamlNode& v) { number(v, where + ".repulsion_weight", 0, 1e6, b.weight); };
      h.erase("cost_weight");
    }
    if (kind == "ObstaclesCritic" || kind == "CostCritic") {
      h["collision_cost"] = num("collision_cost", 0, 1e9, c.collision);
      h["trajectory_point_step"] = stride(c.wall_stride);
      h["obstacle_margin"] = num("obstacle_margin", 0, 10, c.obstacle_margin);  // norm's own
    }
    if (kind == "SocialCritic") {  // norm's own critic: people's personal space
      h["front_sigma"] = num("front_sigma", 0.05, 10, c.social_front);
      h["front_sigma_per_speed"] = num("front_sigma_per_speed", 0, 10, c.social_front_per_speed);
      h["rear_sigma"] = num("rear_sigma", 0.05, 10, c.social_rear);
      h["side_sigma"] = num("side_sigma", 0.05, 10, c.social_side);
      h["cutoff"] = num("cutoff", 1, 50, c.social_cutoff);
      h["trajectory_point_step"] = stride(c.people_stride);
      h["predict_for"] = num("predict_for", 0, 30, c.predict_for);
      h["contact_margin"] = num("contact_margin", 0, 1, c.contact_margin);
    }
    if (kind == "AccelerationCritic") h["trajectory_point_step"] = stride(c.accel_stride);  // norm's own critic
    keys(n, where, h);
  }

  double* weight_of(const std::string& kind) {
    CriticParams& c = p_->mppi.critics;
    if (kind == "ConstraintCritic") return &c.speed_limit;
    if (kind == "CostCritic" || kind == "ObstaclesCritic") return &c.obstacle;
    if (kind == "GoalCritic" || kind == "PathFollowCritic") return &c.goal;
    if (kind == "GoalAngleCritic") return &c.goal_angle;
    if (kind == "PathAlignCritic") return &c.path;
    if (kind == "PathAngleCritic") return &c.path_angle;
    if (kind == "PreferForwardCritic") return &c.forward;
    if (kind == "SocialCritic") return &c.social;
    if (kind == "AccelerationCritic") return &c.accel;
    return nullptr;
  }

  // After the whole file: the period, the critics' list and weights, the
  // smoother's rate.
  void finish() {
    if (dt_given_) {
      if (rate_given_ && std::fabs(model_dt_ * p_->control_rate - 1) > 1e-6)
        error(*dt_node_, "model_dt: " + fmt(model_dt_) + " s is not the controller's period (1 / " +
                             fmt(p_->control_rate) + " Hz): the MPPI here steps at the control rate");
      else p_->control_rate = 1 / model_dt_;
    }
    if (smoothing_node_ && std::fabs(smoothing_rate_ - p_->control_rate) > 1e-6)
      error(*smoothing_node_, "smoothing_frequency: " + fmt(smoothing_rate_) +
                                  " Hz is not the control rate: the smoother here runs once a control cycle");
    for (std::string k : {"TwirlingCritic", "VelocityDeadbandCritic"}) {
      bool listed = std::find(critics_.begin(), critics_.end(), k) != critics_.end();
      if (listed) error(*critics_node_, "critics: " + k + " is not implemented here");
    }
    if (std::count(critics_.begin(), critics_.end(), "CostCritic") &&
        std::count(critics_.begin(), critics_.end(), "ObstaclesCritic"))
      error(*critics_node_, "critics: CostCritic and ObstaclesCritic are one critic here (walls): name one");
    if (std::count(critics_.begin(), critics_.end(), "GoalCritic") &&
        std::count(critics_.begin(), critics_.end(), "PathFollowCritic"))
      error(*critics_node_, "critics: GoalCritic and PathFollowCritic are one critic here (the target ahead on "
                            "the plan): name one");
    for (const auto& [kind, b] : blocks_) {
      double* w = weight_of(kind);
      bool listed = !critics_given_ || std::find(critics_.begin(), critics_.end(), kind) != critics_.end();
      if (!w) continue;
      if (!listed) {
        message(warnings_, blocks_node_[kind]->line, blocks_node_[kind]->col, "warning",
                kind + " is not in the critics list: its block is not used");
        continue;
      }
      if (!std::isnan(b.weight)) *w = b.weight;
      if (!b.enabled) *w = 0;
    }
    if (critics_given_) {
      std::vector<std::string> known = {"ConstraintCritic", "CostCritic", "ObstaclesCritic", "GoalCritic",
                                        "PathFollowCritic", "GoalAngleCritic", "PathAlignCritic", "PathAngleCritic",
                                        "PreferForwardCritic", "SocialCritic", "AccelerationCritic", "TwirlingCritic",
                                        "VelocityDeadbandCritic"};
      for (const std::string& k : critics_)
        if (std::find(known.begin(), known.end(), k) == known.end())
          error(*critics_node_, "critics: unknown critic `" + k + "`" + norm::did_you_mean(k, known));
      // A critic left out of the list does not score.
      for (const std::string& k : known) {
        double* w = weight_of(k);
        bool listed = std::find(critics_.begin(), critics_.end(), k) != critics_.end();
        bool twin_listed = (k == "CostCritic" && std::count(critics_.begin(), critics_.end(), "ObstaclesCritic")) ||
                           (k == "ObstaclesCritic" && std::count(critics_.begin(), critics_.end(), "CostCritic")) ||
                           (k == "GoalCritic" && std::count(critics_.begin(), critics_.end(), "PathFollowCritic")) ||
                           (k == "PathFollowCritic" && std::count(critics_.begin(), critics_.end(), "GoalCritic"));
        if (w && !listed && !twin_listed) *w = 0;
      }
    }
  }

  void smoother(const YamlNode& n) {
    SmootherConfig& s = p_->smoother;
    std::map<std::string, Handler> h = {
        {"smoothing_frequency", [&](const YamlNode& v) {
           if (number(v, "smoothing_frequency", 1, 1000, smoothing_rate_)) smoothing_node_ = &v;
         }},
        {"max_accel", [&](const YamlNode& v) {
           double a[3];
           if (!triple(v, "max_accel", 1, a)) return;
           if (a[0] <= 0 || a[2] <= 0) return error(v, "max_accel: the x and theta accelerations must be above 0");
           s.accel = a[0], s.omega_accel = a[2];
         }},
        {"max_decel", [&](const YamlNode& v) {
           double d[3];
           if (!triple(v, "max_decel", -1, d)) return;  // Nav2 writes decelerations as negative numbers
           if (d[0] <= 0) return error(v, "max_decel: the x deceleration must be below 0 (Nav2's sign)");
           s.decel = d[0];
           decel_theta_ = d[2];
           decel_node_ = &v;
         }},
        {"max_jerk", [&](const YamlNode& v) {  // norm's own: Nav2's smoother limits acceleration only
           double j[3];
           if (!triple(v, "max_jerk", 1, j)) return;
           if (j[0] < 0 || j[2] < 0) return error(v, "max_jerk: the jerks must be 0 (none) or above");
           s.jerk = j[0], s.omega_jerk = j[2];
         }}};
    keys(n, "velocity_smoother", h);
    if (decel_node_ && std::fabs(decel_theta_ - s.omega_accel) > 1e-9)
      message(warnings_, decel_node_->line, decel_node_->col, "warning",
              "max_decel: the angular slow-down here is max_accel's (" + fmt(s.omega_accel) + " rad/s^2), not " +
                  fmt(decel_theta_));
  }

  std::string file_;
  std::vector<std::string>& errors_;
  std::vector<std::string>& warnings_;
  std::size_t errors_before_ = errors_.size();
  NavParams* p_ = nullptr;
  bool rate_given_ = false, dt_given_ = false, critics_given_ = false;
  double model_dt_ = 0.05, smoothing_rate_ = 0, decel_theta_ = 0;
  const YamlNode* dt_node_ = nullptr;
  const YamlNode* smoothing_node_ = nullptr;
  const YamlNode* decel_node_ = nullptr;
  const YamlNode* critics_node_ = nullptr;
  std::vector<std::string> critics_;
  std::map<std::string, CriticBlock> blocks_;
  std::map<std::string, const YamlNode*> blocks_node_;
};

}  // namespace

bool parse_nav2_params(const std::string& file, const std::string& text, NavParams& into,
                       std::vector<std::string>& errors, std::vector<std::string>& warnings) {
  sim::YamlNode root;
  sim::YamlError e;
  if (!sim::parse_yaml(text, root, e)) {
    errors.push_back(printable(file + ":" + std::to_string(e.line) + ":" + std::to_string(e.col) + ": error: " +
                                   e.message,
                               false));
    return false;
  }
  NavParams p = into;
  if (!Reader(file, errors, warnings).run(root, p)) return false;
  into = p;
  return true;
}

bool load_nav2_params(const std::string& path, NavParams& into, std::vector<std::string>& errors,
                      std::vector<std::string>& warnings) {
  std::string text;
  if (std::string why = sim::read_text_file(path, text); !why.empty()) {
    errors.push_back(path + ": error: " + why);
    return false;
  }
  return parse_nav2_params(path, text, into, errors, warnings);
}

}  // namespace norm::nav
