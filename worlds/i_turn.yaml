name: i_turn
description: "I-turn: follow a thin wall east, turn 180 degrees right around its free end at x = 2, come back west."
walls:
  - {name: thin_wall, box: {center: [-0.5, 0.0], size: [5.0, 0.05]}}
starts:
  - {name: start, pose: [-1.0, 0.525, 0.0]}
regions:
  - {name: goal, box: {min: [-1.0, -1.0], max: [0.5, -0.1]}}
task: {behaviour: i_turn, start: start, goal: goal, time_limit: 60.0}
