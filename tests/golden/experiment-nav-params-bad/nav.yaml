# A Nav2 user's file, with slips: a misspelled key, a plugin of another
# controller in the list, a critic this navigator has not.
controller_server:
  ros__parameters:
    controller_frequency: 20.0
    FollowPath:
      plugin: "nav2_mppi_controller::MPPIController"
      batch_size: 2000
      time_step: 56
      visualize: false
      critics: ["ConstraintCritic", "CostCritic", "GoalCritic", "TwirlingCritic"]
      TwirlingCritic:
        enabled: true
        cost_weight: 10.0
velocity_smoother:
  ros__parameters:
    smoothing_frequency: 30.0
    max_velocity: [0.5, 0.0, 2.0]
