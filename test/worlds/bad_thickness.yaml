name: bad
walls:
  - {name: w0, segment: [0, 0, 1, 0], thickness: 0.1}
  - {name: w1, segment: [0, 1, 1, 1], thickness: 0.1}
  - {name: w2, segment: [0, 2, 1, 2], thickness: 0.1}
  - {name: w3, segment: [0, 3, 1, 3], thickness: 0.0}
starts:
  - {name: s, pose: [0.5, 0.5, 0.0]}
