name: straight
description: "Straight wall following: 10 m of wall on the robot's right; reach the far end."
walls:
  - {name: wall, segment: [-1.0, -0.05, 9.0, -0.05], thickness: 0.1}
starts:
  - {name: start, pose: [0.0, 0.5, 0.0]}
regions:
  - {name: goal, box: {min: [7.0, 0.0], max: [8.0, 1.2]}}
task: {behaviour: straight, start: start, goal: goal, time_limit: 60.0}
