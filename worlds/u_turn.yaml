name: u_turn
description: >-
  U-turn: drive north into a dead-end corridor one tile wide (x in [0, 1], y in [0, 2]), turn
  180 degrees at its end, come back out and turn right around its west side.
walls:
  - {name: right_side, box: {center: [1.5, 0.0], size: [1.0, 4.0]}}
  - {name: left_side, box: {center: [-1.0, 1.0], size: [2.0, 2.0]}}
  - {name: end, box: {center: [0.0, 2.05], size: [4.0, 0.1]}}
starts:
  - {name: start, pose: [0.5, -1.0, 1.5707963267948966]}
regions:
  - {name: goal, box: {min: [-1.0, -1.0], max: [-0.3, 0.0]}}
task: {behaviour: u_turn, start: start, goal: goal, time_limit: 60.0}
