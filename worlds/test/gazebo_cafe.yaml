name: gazebo_cafe
description: "Source: gazebosim/gazebo-classic@2bb3e513, worlds/cafe.world (Apache-2.0), with osrf/gazebo_models@8163eb4b cafe and cafe_table (CC-BY-3.0, Nathan Koenig / OSRF); the floor is the cafe's floor slab, 0.1898 m up. Converted by convert_world.py (sdf gazebo_cafe.world): 18 boxes, 0 circles, 8 starts; dropped: 2 actor (it moves), 6 box above the robot and the scan plane, 1 box below 0.02 m (the floor), 1 plane (the floor)."
walls:
  - {name: "cafe/link/wall_1", box: {center: [-5.03, 0.53], size: [0.12, 23.16], yaw: 0.0}}
  - {name: "cafe/link/wall_2", box: {center: [4.24, -0.31], size: [0.12, 21.48], yaw: 0.0}}
  - {name: "cafe/link/wall_3", box: {center: [-1.48, 7.43], size: [7.2, 0.12], yaw: 0.0}}
  - {name: "cafe/link/wall_4", box: {center: [2.09, 8.9], size: [0.12, 3.05], yaw: 0.0}}
  - {name: "cafe/link/wall_5", box: {center: [3.155, 10.4], size: [2.13, 0.12], yaw: 0.0}}
  - {name: "cafe/link/wall_6", box: {center: [0.615, -10.98], size: [7.36, 0.15], yaw: 0.0}}
  - {name: "cafe/link/wall_7", box: {center: [-4.62, -10.98], size: [0.93, 0.15], yaw: 0.0}}
  - {name: "cafe/link/coke", box: {center: [-4.385, 0.26], size: [1.03, 1.03], yaw: 0.0}}
  - {name: "table1/link/column", box: {center: [0.5, -1.6], size: [0.042, 0.042], yaw: 0.0}}
  - {name: "table1/link/base", box: {center: [0.5, -1.6], size: [0.56, 0.56], yaw: 0.0}}
  - {name: "table2/link/column", box: {center: [2.4, -5.5], size: [0.042, 0.042], yaw: 0.0}}
  - {name: "table2/link/base", box: {center: [2.4, -5.5], size: [0.56, 0.56], yaw: 0.0}}
  - {name: "table3/link/column", box: {center: [-1.5, -5.5], size: [0.042, 0.042], yaw: 0.0}}
  - {name: "table3/link/base", box: {center: [-1.5, -5.5], size: [0.56, 0.56], yaw: 0.0}}
  - {name: "table4/link/column", box: {center: [2.4, -9.0], size: [0.042, 0.042], yaw: 0.0}}
  - {name: "table4/link/base", box: {center: [2.4, -9.0], size: [0.56, 0.56], yaw: 0.0}}
  - {name: "table5/link/column", box: {center: [-1.5, -9.0], size: [0.042, 0.042], yaw: 0.0}}
  - {name: "table5/link/base", box: {center: [-1.5, -9.0], size: [0.56, 0.56], yaw: 0.0}}
starts:
  - {name: s1, pose: [-0.720000000, -9.000000000, -1.570796326795]}
  - {name: s2, pose: [3.405000000, 9.840000000, -3.141592653590]}
  - {name: s3, pose: [-4.135000000, 1.275000000, 0.000000000000]}
  - {name: s4, pose: [1.280000000, -1.600000000, -1.570796326795]}
  - {name: s5, pose: [3.180000000, -5.500000000, -1.570796326795]}
  - {name: s6, pose: [-1.500000000, -4.720000000, 0.000000000000]}
  - {name: s7, pose: [3.180000000, -9.000000000, -1.570796326795]}
  - {name: s8, pose: [2.650000000, 7.650000000, -1.570796326795]}
