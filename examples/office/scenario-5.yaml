# Scenario 5: the open area with two moving people.
name: office-5
map: office-map.yaml
duration: 85
seed: 1
robot: {start: [57, 5], max_speed: 1.0, radius: 0.3}
person: {path: [[58, 5], [77, 5]], speed: 0.8, wait_for_robot: 6}
pedestrians:
  # 4. in the open area: one crosses, one comes head-on
  - {start: [70, -3], waypoints: [[70, 13], [70, -3]], speed: 1.1}
  - {start: [78, 4], waypoints: [[60, 4], [78, 4]], speed: 1.0}
