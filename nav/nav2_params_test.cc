#include "nav/nav2_params.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace norm::nav;

namespace {

struct Read {
  bool ok = false;
  NavParams p;
  std::vector<std::string> errors, warnings;
};

Read read(const std::string& text) {
  Read r;
  r.ok = parse_nav2_params("p.yaml", text, r.p, r.errors, r.warnings);
  return r;
}

const char* const kHead =
    "controller_server:\n"
    "  ros__parameters:\n"
    "    FollowPath:\n"
    "      plugin: \"nav2_mppi_controller::MPPIController\"\n";

}  // namespace

TEST_CASE("the shipped nav2_params.yaml holds this navigator's defaults, key for key") {
  NavParams p;
  p.mppi.samples = 7, p.mppi.critics.goal = -1, p.smoother.jerk = -1, p.control_rate = 3;  // all overwritten
  p.mppi.critics.accel = -1, p.mppi.critics.accel_stride = 1, p.mppi.v_std = -1, p.mppi.gentle_below = -1;
  std::vector<std::string> errors, warnings;
  REQUIRE(load_nav2_params(NORM_SOURCE_DIR "/examples/office/nav2_params.yaml", p, errors, warnings));
  CHECK(errors.empty());
  CHECK(warnings.empty());
  const NavParams d;  // the compiled-in defaults, by their own initializers
  CHECK(p.control_rate == d.control_rate);
  CHECK(p.mppi.samples == d.mppi.samples);
  CHECK(p.mppi.steps == d.mppi.steps);
  CHECK(p.mppi.temperature == d.mppi.temperature);
  CHECK(p.mppi.gamma == d.mppi.gamma);
  CHECK(p.mppi.v_std == d.mppi.v_std);
  CHECK(p.mppi.w_std == d.mppi.w_std);
  CHECK(p.mppi.noise_correlation == d.mppi.noise_correlation);
  CHECK(p.mppi.gentle_below == d.mppi.gentle_below);
  const CriticParams &c = p.mppi.critics, &e = d.mppi.critics;
  CHECK(c.goal == e.goal);
  CHECK(c.lookahead_speed == e.lookahead_speed);
  CHECK(c.path == e.path);
  CHECK(c.path_stride == e.path_stride);
  CHECK(c.path_points == e.path_points);
  CHECK(c.obstacle == e.obstacle);
  CHECK(c.obstacle_margin == e.obstacle_margin);
  CHECK(c.wall_stride == e.wall_stride);
  CHECK(c.collision == e.collision);
  CHECK(c.social == e.social);
  CHECK(c.social_front == e.social_front);
  CHECK(c.social_front_per_speed == e.social_front_per_speed);
  CHECK(c.social_rear == e.social_rear);
  CHECK(c.social_side == e.social_side);
  CHECK(c.social_cutoff == e.social_cutoff);
  CHECK(c.people_stride == e.people_stride);
  CHECK(c.contact_stride == e.contact_stride);
  CHECK(c.predict_for == e.predict_for);
  CHECK(c.contact_margin == e.contact_margin);
  CHECK(c.forward == e.forward);
  CHECK(c.speed_limit == e.speed_limit);
  CHECK(c.accel == e.accel);
  CHECK(c.accel_stride == e.accel_stride);
  CHECK(c.path_angle == e.path_angle);
  CHECK(c.path_angle_from == e.path_angle_from);
  CHECK(c.goal_angle == e.goal_angle);
  CHECK(c.goal_angle_within == e.goal_angle_within);
  CHECK(p.smoother.accel == d.smoother.accel);
  CHECK(p.smoother.decel == d.smoother.decel);
  CHECK(p.smoother.jerk == d.smoother.jerk);
  CHECK(p.smoother.omega_accel == d.smoother.omega_accel);
  CHECK(p.smoother.omega_jerk == d.smoother.omega_jerk);
}

TEST_CASE("Nav2's names map onto the navigator's") {
  Read r = read(std::string(kHead) +
                "      batch_size: 2000\n      time_steps: 40\n      model_dt: 0.1\n      temperature: 0.3\n"
                "      gamma: 0.015\n      vx_std: 0.3\n      wz_std: 0.5\n"
                "      critics: [\"ConstraintCritic\", \"CostCritic\", \"GoalCritic\", \"PreferForwardCritic\"]\n"
                "      ConstraintCritic: {cost_weight: 5.0}\n"
                "      CostCritic: {cost_weight: 3.5, collision_cost: 1000000.0, trajectory_point_step: 3}\n"
                "      GoalCritic: {cost_weight: 6.0}\n"
                "      PreferForwardCritic: {enabled: false, cost_weight: 9.0}\n"
                "velocity_smoother:\n  ros__parameters:\n    smoothing_frequency: 10.0\n"
                "    max_accel: [1.0, 0.0, 3.0]\n    max_decel: [-2.0, 0.0, -3.0]\n");
  CHECK(r.errors == std::vector<std::string>{});
  REQUIRE(r.ok);
  CHECK(r.p.control_rate == 10);  // from model_dt
  CHECK(r.p.mppi.samples == 2000);
  CHECK(r.p.mppi.steps == 40);
  CHECK(r.p.mppi.temperature == 0.3);
  CHECK(r.p.mppi.gamma == 0.015);
  CHECK(r.p.mppi.v_std == 0.3);
  CHECK(r.p.mppi.w_std == 0.5);
  CHECK(r.p.mppi.critics.speed_limit == 5);
  CHECK(r.p.mppi.critics.obstacle == 3.5);
  CHECK(r.p.mppi.critics.collision == 1e6);
  CHECK(r.p.mppi.critics.wall_stride == 3);
  CHECK(r.p.mppi.critics.goal == 6);
  CHECK(r.p.mppi.critics.forward == 0);  // enabled: false
  // left out of the list: not scored
  CHECK(r.p.mppi.critics.path == 0);
  CHECK(r.p.mppi.critics.path_angle == 0);
  CHECK(r.p.mppi.critics.goal_angle == 0);
  CHECK(r.p.mppi.critics.social == 0);
  CHECK(r.p.smoother.accel == 1);
  CHECK(r.p.smoother.decel == 2);
  CHECK(r.p.smoother.omega_accel == 3);
}

TEST_CASE("keys the navigator cannot follow are errors, keys without effect warnings, each with its line") {
  Read r = read(std::string(kHead) +
                "      batchsize: 2000\n"
                "      motion_model: \"Omni\"\n"
                "      iteration_count: 2\n"
                "      visualize: true\n"
                "      vx_max: 0.5\n"
                "      critics: [\"ConstraintCritic\", \"TwirlingCritic\", \"GoalCriti\"]\n"
                "      ConstraintCritic: {cost_power: 2}\n"
                "bt_navigator:\n  ros__parameters: {}\n");
  CHECK_FALSE(r.ok);
  CHECK(r.errors == std::vector<std::string>{
                        "p.yaml:5:7: error: `FollowPath`: unknown key `batchsize`; did you mean `batch_size`?",
                        "p.yaml:6:21: error: FollowPath.motion_model: the robot is DiffDrive, not Omni",
                        "p.yaml:7:24: error: FollowPath.iteration_count: this MPPI runs one iteration a cycle, not 2",
                        "p.yaml:11:38: error: FollowPath.ConstraintCritic.cost_power: the critics here are linear in "
                        "their measure (1), not 2",
                        "p.yaml:10:16: error: critics: TwirlingCritic is not implemented here",
                        "p.yaml:10:16: error: critics: unknown critic `GoalCriti`; did you mean `GoalCritic`?"});
  CHECK(r.warnings == std::vector<std::string>{
                          "p.yaml:8:7: warning: `FollowPath.visualize` has no effect here: no visualization",
                          "p.yaml:9:7: warning: `FollowPath.vx_max` has no effect here: the robot's limits come from "
                          "the scenario (robot: max_speed)",
                          "p.yaml:12:1: warning: `bt_navigator`: not read here (norm reads controller_server and "
                          "velocity_smoother)"});
}

TEST_CASE("the period and the plugin must be this navigator's") {
  Read dwb = read(
      "controller_server:\n  ros__parameters:\n    FollowPath:\n      plugin: \"dwb_core::DWBLocalPlanner\"\n");
  CHECK(dwb.errors == std::vector<std::string>{"p.yaml:4:7: error: FollowPath.plugin: this navigator is "
                                               "nav2_mppi_controller::MPPIController, not dwb_core::DWBLocalPlanner"});
  Read dt = read("controller_server:\n  ros__parameters:\n    controller_frequency: 20.0\n    FollowPath:\n"
                 "      plugin: \"nav2_mppi_controller::MPPIController\"\n      model_dt: 0.1\n");
  CHECK(dt.errors == std::vector<std::string>{
                         "p.yaml:6:17: error: model_dt: 0.1 s is not the controller's period (1 / 20 Hz): the MPPI "
                         "here steps at the control rate"});
  Read range = read(std::string(kHead) + "      batch_size: 5\n      temperature: hot\n");
  CHECK(range.errors == std::vector<std::string>{
                            "p.yaml:5:19: error: FollowPath.batch_size: 5 is out of range [16, 100000]",
                            "p.yaml:6:20: error: FollowPath.temperature: expected a number"});
  Read bad = read("controller_server: [1, 2\n");
  CHECK_FALSE(bad.ok);
  REQUIRE(bad.errors.size() == 1);
  CHECK(bad.errors[0].rfind("p.yaml:", 0) == 0);
}
