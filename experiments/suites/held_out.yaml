description: >-
  Reported once per release, never chosen on: generated rooms and every generator family on the
  held-out seeds 9800+ (earlier releases used 9000-9519 and 9700-9719), under the validation
  suite's conditions.
seconds: 300
world_sets:
  paper: paper
  rooms: gen:9800-9819
  polygon: polygon:9800-9809
  pillars: pillars:9800-9809
  clutter: clutter:9800-9809
  furniture: furniture:9800-9809
  floorplan: floorplan:9800-9809
  curved: curved:9800-9809
conditions:
  10hz: []
  5hz: [--scan-rate, "5"]
  10hz_real: [--latency, "0.1", --accel-limits]
  5hz_real: [--scan-rate, "5", --latency, "0.1", --accel-limits]
