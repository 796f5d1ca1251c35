# Scenario 3: path interference; the person's path passes standing people.
name: office-3
map: office-map.yaml
duration: 80
seed: 1
robot: {start: [39, 5], max_speed: 1.0, radius: 0.3}
person: {path: [[40, 5], [58, 5]], speed: 0.8, wait_for_robot: 6}
pedestrians:
  # 3. standing people near the path
  - {start: [45, 6.2], standing: true, group: 1}
  - {start: [45.6, 6.6], standing: true, group: 1}
  - {start: [50, 3.8], standing: true}
  - {start: [53, 6.1], standing: true, group: 2}
  - {start: [53.7, 5.9], standing: true, group: 2}
