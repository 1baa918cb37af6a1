name: u_turn
description: >-
  U-turn: a dead-end corridor one tile wide (x in [0, 1], closed at y = 2, open at y = -1.5).
  The robot starts inside heading for the dead end; the goal lies behind it, so it is reached
  only by turning 180 degrees at the end and driving back out.
walls:
  - {name: right_side, box: {center: [1.5, 0.25], size: [1.0, 3.5]}}
  - {name: left_side, box: {center: [-0.5, 0.25], size: [1.0, 3.5]}}
  - {name: end, box: {center: [0.5, 2.05], size: [3.0, 0.1]}}
starts:
  - {name: start, pose: [0.5, -0.5, 1.5707963267948966]}
regions:
  - {name: goal, box: {min: [0.0, -1.5], max: [1.0, -1.0]}}
task: {behaviour: u_turn, start: start, goal: goal, time_limit: 60.0}
