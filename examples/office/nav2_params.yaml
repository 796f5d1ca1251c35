# The navigator's parameters for the office scenarios, in Nav2's layout
# (nav2_params.yaml): `norm experiment` reads this file unless --nav-params
# names another. Every value here is this navigator's default; the names are
# Nav2's, mapped as docs/navigation.md says. Keys marked "norm's own" are not
# Nav2's; keys Nav2 has that change nothing here are warned about by name.
controller_server:
  ros__parameters:
    controller_frequency: 20.0
    controller_plugins: ["FollowPath"]
    FollowPath:
      plugin: "nav2_mppi_controller::MPPIController"
      motion_model: "DiffDrive"
      time_steps: 56
      model_dt: 0.05
      batch_size: 1000
      iteration_count: 1
      vx_std: 0.15              # Nav2: 0.2 (docs/navigation.md: with the acceleration critic)
      wz_std: 0.4
      temperature: 0.8          # Nav2: 0.3, with its own critic weights (docs/navigation.md)
      gamma: 0.003              # Nav2: 0.015
      noise_correlation: 0.99   # norm's own: each sample's noise from one step to the next (Nav2: white, 0)
      gentle_below: 0.7         # norm's own: m/s; below this limit, vx_std and the acceleration weight scale with it (Nav2: 0, off)
      critics: ["ConstraintCritic", "ObstaclesCritic", "SocialCritic", "PathFollowCritic", "PathAlignCritic",
                "PathAngleCritic", "GoalAngleCritic", "PreferForwardCritic", "AccelerationCritic"]
      ConstraintCritic:         # the admissible speed (the norms' limit): per (m/s)^2 above it, per second
        enabled: true
        cost_power: 1
        cost_weight: 40.0
      ObstaclesCritic:          # walls, through the distance field
        enabled: true
        repulsion_weight: 16.0  # per m inside obstacle_margin, averaged over the trajectory
        collision_cost: 10000.0
        obstacle_margin: 0.4    # norm's own: m beyond the robot's radius where walls start to cost
        trajectory_point_step: 2
      SocialCritic:             # norm's own: people's personal space, where they will be
        enabled: true
        cost_weight: 8.0
        front_sigma: 1.2
        front_sigma_per_speed: 0.8
        rear_sigma: 0.5
        side_sigma: 0.5
        cutoff: 12.0
        trajectory_point_step: 4
        predict_for: 2.8
        contact_margin: 0.05
      PathFollowCritic:         # the target ahead on the plan (Nav2's GoalCritic too: one critic here)
        enabled: true
        cost_power: 1
        cost_weight: 6.0
        lookahead_speed: 1.0    # norm's own: the target is this speed times the horizon ahead
      PathAlignCritic:          # the distance to the plan
        enabled: true
        cost_power: 1
        cost_weight: 4.0
        trajectory_point_step: 8
      PathAngleCritic:
        enabled: true
        cost_power: 1
        cost_weight: 1.6
        max_angle_to_furthest: 0.785
      GoalAngleCritic:
        enabled: true
        cost_power: 1
        cost_weight: 1.2
        threshold_to_consider: 1.0
      PreferForwardCritic:
        enabled: true
        cost_power: 1
        cost_weight: 4.0
      AccelerationCritic:       # norm's own: per (m/s^2)^2 of the mean acceleration over each trajectory_point_step steps, per second
        enabled: true
        cost_power: 1
        cost_weight: 30.0
        trajectory_point_step: 8

velocity_smoother:
  ros__parameters:
    smoothing_frequency: 20.0
    max_accel: [0.5, 0.0, 2.0]
    max_decel: [-1.5, 0.0, -2.0]
    max_jerk: [3.0, 0.0, 12.0]  # norm's own: Nav2's smoother limits acceleration only
