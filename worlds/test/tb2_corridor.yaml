name: tb2_corridor
description: "Source: turtlebot/turtlebot_simulator@beae4b3c, turtlebot_gazebo/worlds/corridor.world (BSD). Converted by convert_world.py (sdf tb2_corridor.world): 8 boxes, 0 circles, 8 starts; dropped: 1 plane (the floor)."
walls:
  - {name: "grey_wall/link/collision", box: {center: [-4.45669, 4.51369], size: [7.5, 0.2], yaw: 0.0}}
  - {name: "grey_wall_0/link/collision", box: {center: [-4.17438, -2.94975], size: [7.5, 0.2], yaw: 0.0}}
  - {name: "grey_wall_1/link/collision", box: {center: [-8.24091, 0.730795], size: [7.5, 0.2], yaw: -1.53854}}
  - {name: "grey_wall_2/link/collision", box: {center: [-4.55904, 0.0], size: [7.5, 0.2], yaw: 0.0}}
  - {name: "grey_wall_3/link/collision", box: {center: [1.76758, 0.74778], size: [7.5, 0.2], yaw: -1.57102}}
  - {name: "grey_wall_4/link/collision", box: {center: [0.431481, -2.92293], size: [7.5, 0.2], yaw: 0.0}}
  - {name: "grey_wall_5/link/collision", box: {center: [-2.0, 2.0], size: [7.5, 0.2], yaw: 0.0}}
  - {name: "grey_wall_6/link/collision", box: {center: [3.0, 4.52028], size: [7.5, 0.2], yaw: 0.0}}
starts:
  - {name: s1, pose: [-7.674380000, -2.349750000, 0.000000000000]}
  - {name: s2, pose: [1.168139198, 3.247914141, 1.570572653590]}
  - {name: s3, pose: [-1.568519000, -2.322930000, 0.000000000000]}
  - {name: s4, pose: [-4.500000000, 2.600000000, 0.000000000000]}
  - {name: s5, pose: [1.167356342, -0.252085771, 1.570572653590]}
  - {name: s6, pose: [-4.809040000, -0.600000000, -3.141592653590]}
  - {name: s7, pose: [-1.500000000, 1.400000000, -3.141592653590]}
  - {name: s8, pose: [-7.309040000, 0.600000000, 0.000000000000]}
