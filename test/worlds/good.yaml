name: good
description: "A 4 x 2 m box room with a pillar, for the unit tests."
walls:
  - {name: south, segment: [0.0, 0.0, 4.0, 0.0], thickness: 0.1}
  - {name: north, segment: [0.0, 2.0, 4.0, 2.0], thickness: 0.1}
  - {name: west, segment: [0.0, 0.0, 0.0, 2.0], thickness: 0.1}
  - {name: east, segment: [4.0, 0.0, 4.0, 2.0], thickness: 0.1}
  - {name: pillar, box: {center: [3.0, 1.0], size: [0.2, 0.4], yaw: 0.0}}
starts:
  - {name: a, pose: [1.0, 1.0, 0.0]}
  - {name: b, pose: [1.0, 0.55, 3.141592653589793]}
regions:
  - {name: goal, box: {min: [3.5, 0.1], max: [3.9, 1.9]}}
  - {name: tri, polygon: [[0.1, 0.1], [1.0, 0.1], [0.1, 1.0]]}
lap: [goal, tri]
task: {behaviour: straight, start: a, goal: goal, time_limit: 30.0}
