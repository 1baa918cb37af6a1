name: stdr_simple_rooms
description: "Source: turtlebot/turtlebot_simulator@beae4b3c, turtlebot_stdr/maps/simple_rooms.png (BSD). Converted by convert_world.py (grid simple_rooms.yaml): 20 boxes, 0 circles, 8 starts; dropped: nothing."
walls:
  - {name: "cells1", box: {center: [10.0, 14.625], size: [20.0, 0.75], yaw: 0.0}}
  - {name: "cells2", box: {center: [0.375, 11.75], size: [0.75, 5.0], yaw: 0.0}}
  - {name: "cells3", box: {center: [6.65, 11.75], size: [0.7, 5.0], yaw: 0.0}}
  - {name: "cells4", box: {center: [12.925, 11.75], size: [0.75, 5.0], yaw: 0.0}}
  - {name: "cells5", box: {center: [19.425, 11.75], size: [1.15, 5.0], yaw: 0.0}}
  - {name: "cells6", box: {center: [2.0, 8.875], size: [4.0, 0.75], yaw: 0.0}}
  - {name: "cells7", box: {center: [6.625, 8.875], size: [2.25, 0.75], yaw: 0.0}}
  - {name: "cells8", box: {center: [11.65, 8.875], size: [4.8, 0.75], yaw: 0.0}}
  - {name: "cells9", box: {center: [17.775, 8.875], size: [4.45, 0.75], yaw: 0.0}}
  - {name: "cells10", box: {center: [0.375, 7.55], size: [0.75, 1.9], yaw: 0.0}}
  - {name: "cells11", box: {center: [19.45, 7.55], size: [1.1, 1.9], yaw: 0.0}}
  - {name: "cells12", box: {center: [2.0, 6.2], size: [4.0, 0.8], yaw: 0.0}}
  - {name: "cells13", box: {center: [6.625, 6.2], size: [2.25, 0.8], yaw: 0.0}}
  - {name: "cells14", box: {center: [11.65, 6.2], size: [4.8, 0.8], yaw: 0.0}}
  - {name: "cells15", box: {center: [17.775, 6.2], size: [4.45, 0.8], yaw: 0.0}}
  - {name: "cells16", box: {center: [0.35, 3.3], size: [0.7, 5.0], yaw: 0.0}}
  - {name: "cells17", box: {center: [6.6, 3.3], size: [0.7, 5.0], yaw: 0.0}}
  - {name: "cells18", box: {center: [12.875, 3.3], size: [0.75, 5.0], yaw: 0.0}}
  - {name: "cells19", box: {center: [19.4, 3.3], size: [1.2, 5.0], yaw: 0.0}}
  - {name: "cells20", box: {center: [10.0, 0.4], size: [20.0, 0.8], yaw: 0.0}}
starts:
  - {name: s1, pose: [1.250000000, 1.300000000, 0.000000000000]}
  - {name: s2, pose: [18.250000000, 13.750000000, -3.141592653590]}
  - {name: s3, pose: [5.250000000, 13.750000000, -3.141592653590]}
  - {name: s4, pose: [14.250000000, 1.300000000, 0.000000000000]}
  - {name: s5, pose: [8.250000000, 6.200000000, -1.570796326795]}
  - {name: s6, pose: [1.250000000, 8.050000000, -1.570796326795]}
  - {name: s7, pose: [18.400000000, 7.050000000, 1.570796326795]}
  - {name: s8, pose: [12.050000000, 11.500000000, 1.570796326795]}
