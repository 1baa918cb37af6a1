name: outside_corner
description: "90 degree outside corner: follow the top of a block east, turn right around its corner, go south."
walls:
  - {name: block, box: {center: [0.0, -1.5], size: [4.0, 3.0]}}
starts:
  - {name: start, pose: [-1.0, 0.5, 0.0]}
regions:
  - {name: goal, box: {min: [2.0, -2.5], max: [3.0, -1.5]}}
task: {behaviour: outside_corner, start: start, goal: goal, time_limit: 60.0}
