name: broken
duration: 60
walls:
  - [0, 0, 20, 0]
  - [0, 3, 20, 3]
regions:
  - {name: hall, topology: corridor, polygon: [[0, 0], [20, 0], [20, 3], [0, 3]]}
queues:
  - {name: coffee, head: [18, 1.5], direction: 180}
robot: &r {start: [1, 1.5]}
extra: *r
person: {path: [[2, 1.5], [19, 1.5]], speed: 0.3}
pedestrians:
  - {start: [10, 1], waypoints: [[15, 2], [5, 2]], speed: 1.1}
  - {start: [16, 1.5], queue: coffee}
