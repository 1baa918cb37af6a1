description: >-
  The human-made test worlds (worlds/test/: converted public robot-simulation worlds, their
  provenance in worlds/test/README.md). Reported once per release; nothing is chosen on them.
seconds: 300
world_sets:
  all: "dir:{package}/worlds/test"
  stdr_hospital_section: "{package}/worlds/test/stdr_hospital_section.yaml"
  stdr_robocup: "{package}/worlds/test/stdr_robocup.yaml"
  stdr_simple_rooms: "{package}/worlds/test/stdr_simple_rooms.yaml"
  tb2_corridor: "{package}/worlds/test/tb2_corridor.yaml"
  pal_small_office: "{package}/worlds/test/pal_small_office.yaml"
  pal_pal_office: "{package}/worlds/test/pal_pal_office.yaml"
  pal_home: "{package}/worlds/test/pal_home.yaml"
  gazebo_cafe: "{package}/worlds/test/gazebo_cafe.yaml"
conditions:
  10hz: []
  5hz: [--scan-rate, "5"]
  10hz_real: [--latency, "0.1", --accel-limits]
  5hz_real: [--scan-rate, "5", --latency, "0.1", --accel-limits]
