# Scenario 1: the queueing zone; the followed person joins the queue at the counter.
name: office-1
map: office-map.yaml
duration: 110
seed: 1
robot: {start: [1, 5], max_speed: 1.0, radius: 0.3}
person: {path: [[2, 5], [8.5, 4], [16, 5], [20, 5]], speed: 0.8, queue: counter, queue_after: 1, wait_for_robot: 6}
pedestrians:
  # 1. three people queue at the counter
  - {start: [6, 2.5], queue: counter}
  - {start: [7.5, 2], queue: counter}
  - {start: [5, 1.5], queue: counter}
