name: paper
description: >-
  The paper's training world on 1 m tiles: an 8 x 6 m room (interior [0, 8] x [0, 6]) with a
  2 x 1 m block against the south wall (outside corners), a 2.2 m thin wall standing out from the
  west wall (I-turn around its free end) and a 1 m wide, 2 m deep dead-end corridor in the
  north-east between the east wall and a thin wall hanging from the north wall (U-turn, then an
  I-turn around that wall's free end). A right-wall follower at 0.5 m, moving counter-clockwise, meets every
  feature in one lap: south wall, block, east wall, corridor, north wall, west wall, thin wall.
walls:
  # Outer walls: 0.1 m thick, centre lines 0.05 m outside the tiles so the inner faces lie on them.
  - {name: south, segment: [-0.05, -0.05, 8.05, -0.05], thickness: 0.1}
  - {name: east, segment: [8.05, -0.05, 8.05, 6.05], thickness: 0.1}
  - {name: north, segment: [8.05, 6.05, -0.05, 6.05], thickness: 0.1}
  - {name: west, segment: [-0.05, 6.05, -0.05, -0.05], thickness: 0.1}
  # Outside corners: a 2 x 1 m block on the south wall, x in [3, 5], y in [0, 1].
  - {name: block, box: {center: [4.0, 0.5], size: [2.0, 1.0]}}
  # I-turn: a thin wall from the west wall to its free end at x = 2.2, y = 3.
  - {name: thin_wall, box: {center: [1.1, 3.0], size: [2.2, 0.05]}}
  # U-turn: a thin wall hanging from the north wall 1 m from the east wall leaves the dead-end
  # corridor x in [7, 8], y in [4, 6]; a robot following the east wall drives straight into it.
  - {name: corridor_wall, box: {center: [6.975, 5.0], size: [0.05, 2.0]}}
starts:
  # All 0.5 m from the wall on the robot's right, heading along it (counter-clockwise lap).
  - {name: south, pose: [1.0, 0.5, 0.0]}
  - {name: block_top, pose: [3.6, 1.5, 0.0]}
  - {name: east, pose: [7.5, 1.0, 1.5707963267948966]}
  - {name: corridor, pose: [7.5, 4.3, 1.5707963267948966]}
  - {name: north, pose: [3.5, 5.5, 3.141592653589793]}
  - {name: west, pose: [0.5, 5.0, -1.5707963267948966]}
  - {name: thin_north, pose: [0.9, 3.525, 0.0]}
  - {name: thin_south, pose: [1.6, 2.475, 3.141592653589793]}
regions:
  # Lap checkpoints, in traversal order from the south start.
  - {name: cp_block, box: {min: [3.0, 1.0], max: [5.0, 2.0]}}
  - {name: cp_east, box: {min: [7.0, 1.5], max: [8.0, 3.0]}}
  - {name: cp_corridor, box: {min: [7.0, 5.0], max: [8.0, 6.0]}}
  - {name: cp_north, box: {min: [1.0, 5.0], max: [4.0, 6.0]}}
  - {name: cp_i_turn, box: {min: [2.2, 2.3], max: [3.0, 3.7]}}
  - {name: cp_south_west, box: {min: [0.0, 0.0], max: [2.0, 1.0]}}
lap: [cp_block, cp_east, cp_corridor, cp_north, cp_i_turn, cp_south_west]
