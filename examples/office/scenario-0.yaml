# Scenario 0: the whole office map, all four sections (2-4.5 minutes with the robot).
name: office-0
map: office-map.yaml
duration: 320
seed: 1
robot: {start: [1, 5], max_speed: 1.0, radius: 0.3}
person: {path: [[2, 5], [8.5, 4], [16, 5], [40, 5], [58, 5], [77, 5]], speed: 0.8, queue: counter, queue_after: 1, wait_for_robot: 6}
pedestrians:
  # 1. three people queue at the counter
  - {start: [6, 2.5], queue: counter}
  - {start: [7.5, 2], queue: counter}
  - {start: [5, 1.5], queue: counter}
  # 2. people cross at both intersections; one comes head-on along the corridor
  - {start: [27, 1], waypoints: [[27, 9], [27, 1]], speed: 1.0}
  - {start: [35, 9], waypoints: [[35, 1], [35, 9]], speed: 1.1}
  - {start: [39, 5.3], waypoints: [[19, 5.3], [39, 5.3]], speed: 1.0}
  # 3. standing people near the path
  - {start: [45, 6.2], standing: true, group: 1}
  - {start: [45.6, 6.6], standing: true, group: 1}
  - {start: [50, 3.8], standing: true}
  - {start: [53, 6.1], standing: true, group: 2}
  - {start: [53.7, 5.9], standing: true, group: 2}
  # 4. in the open area: one crosses, one comes head-on
  - {start: [70, -3], waypoints: [[70, 13], [70, -3]], speed: 1.1}
  - {start: [78, 4], waypoints: [[60, 4], [78, 4]], speed: 1.0}
  # ... one walks along, one crosses diagonally, one walks along further out
  - {start: [60, 7], waypoints: [[78, 7], [60, 7]], speed: 1.2}
  - {start: [62, 12], waypoints: [[76, -2], [62, 12]], speed: 0.9}
  - {start: [64, 2], waypoints: [[79, 2], [64, 2]], speed: 1.3}
