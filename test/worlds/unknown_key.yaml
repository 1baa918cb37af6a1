name: bad
walls:
  - {name: w0, segment: [0, 0, 1, 0], thickness: 0.1, colour: red}
starts:
  - {name: s, pose: [0.5, 0.5, 0.0]}
