# The office map of the thesis (its Figure 4), in four sections along x:
#   1. x 0-18    a room with a queue at a counter (the followed person queues)
#   2. x 18-40   a corridor (3 m wide) crossed by two corridors: intersections
#   3. x 40-58   a hall where standing people are near the person's path
#   4. x 58-80   an open area where people cross, walk along, come head-on
# Metres. Scenarios 0-5 (scenario-*.yaml) share this map.
walls:
  # 1. the queue room
  - [0, 0, 18, 0]
  - [0, 10, 18, 10]
  - [0, 0, 0, 10]
  - [18, 0, 18, 3.5]
  - [18, 6.5, 18, 10]
  # 2. the corridor, with gaps where the crossing corridors meet it
  - [18, 3.5, 26, 3.5]
  - [28, 3.5, 34, 3.5]
  - [36, 3.5, 40, 3.5]
  - [18, 6.5, 26, 6.5]
  - [28, 6.5, 34, 6.5]
  - [36, 6.5, 40, 6.5]
  - [26, 0, 26, 3.5]
  - [28, 0, 28, 3.5]
  - [26, 6.5, 26, 10]
  - [28, 6.5, 28, 10]
  - [34, 0, 34, 3.5]
  - [36, 0, 36, 3.5]
  - [34, 6.5, 34, 10]
  - [36, 6.5, 36, 10]
  # 3. the hall
  - [40, 0, 40, 3.5]
  - [40, 6.5, 40, 10]
  - [40, 0, 58, 0]
  - [40, 10, 58, 10]
  # 4. the open area
  - [58, -5, 58, 0]
  - [58, 10, 58, 15]
  - [58, -5, 80, -5]
  - [58, 15, 80, 15]
  - [80, -5, 80, 15]
regions:  # the first that contains the robot wins; elsewhere: open
  - {name: crossing-a, topology: on-intersection, polygon: [[26, 3.5], [28, 3.5], [28, 6.5], [26, 6.5]]}
  - {name: crossing-b, topology: on-intersection, polygon: [[34, 3.5], [36, 3.5], [36, 6.5], [34, 6.5]]}
  - {name: before-a, topology: nearing-intersection, polygon: [[23.5, 3.5], [26, 3.5], [26, 6.5], [23.5, 6.5]]}
  - {name: before-b, topology: nearing-intersection, polygon: [[31.5, 3.5], [34, 3.5], [34, 6.5], [31.5, 6.5]]}
  - {name: corridor, topology: corridor, polygon: [[18, 3.5], [40, 3.5], [40, 6.5], [18, 6.5]]}
queues:
  - {name: counter, head: [9, 8.5], direction: -90, spacing: 0.8, service_time: 8}
