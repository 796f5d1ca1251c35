name: broken
duration: -5
walls: [[[0, 0], [10, 0]]]
robot: {start: [1, 1]}
person: {path: [[2, 1]], speed: 0.8}
