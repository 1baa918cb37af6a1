name: inside_corner
description: "90 degree inside corner: follow the south wall east, turn left at the east wall, go north."
walls:
  - {name: south, segment: [-1.0, -0.05, 4.05, -0.05], thickness: 0.1}
  - {name: east, segment: [4.05, -0.05, 4.05, 4.0], thickness: 0.1}
starts:
  - {name: start, pose: [0.0, 0.5, 0.0]}
regions:
  - {name: goal, box: {min: [3.0, 2.0], max: [4.0, 3.0]}}
task: {behaviour: inside_corner, start: start, goal: goal, time_limit: 60.0}
