description: >-
  Where variants are chosen: paper.yaml, generated rooms and every generator family on the
  validation seeds (2000+), at the paper's 10 Hz and the LDS-01's 5 Hz, without and with the real
  robot's 100 ms scan-to-command latency and acceleration limits.
seconds: 300
world_sets:
  paper: paper
  rooms: gen:2000-2009
  polygon: polygon:2000-2004
  pillars: pillars:2000-2004
  clutter: clutter:2000-2004
  furniture: furniture:2000-2004
  floorplan: floorplan:2000-2004
  curved: curved:2000-2004
conditions:
  10hz: []
  5hz: [--scan-rate, "5"]
  10hz_real: [--latency, "0.1", --accel-limits]
  5hz_real: [--scan-rate, "5", --latency, "0.1", --accel-limits]
