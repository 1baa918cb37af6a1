name: bad
walls:
  - {name: block, box: {center: [0, 0], size: [1, 1]}}
starts:
  - {name: ok, pose: [2.0, 0.0, 0.0]}
  - {name: inside, pose: [0.1, 0.1, 0.0]}
