# Scenario 2: the corridor and its two intersections.
name: office-2
map: office-map.yaml
duration: 100
seed: 1
robot: {start: [16, 5], max_speed: 1.0, radius: 0.3}
person: {path: [[17, 5], [40, 5]], speed: 0.8, wait_for_robot: 6}
pedestrians:
  # 2. people cross at both intersections; one comes head-on along the corridor
  - {start: [27, 1], waypoints: [[27, 9], [27, 1]], speed: 1.0}
  - {start: [35, 9], waypoints: [[35, 1], [35, 9]], speed: 1.1}
  - {start: [39, 5.3], waypoints: [[19, 5.3], [39, 5.3]], speed: 1.0}
