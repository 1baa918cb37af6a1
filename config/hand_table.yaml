format: wallfollow_rl/q_table
format_version: 2
metadata:
  algorithm: hand_written
  package_version: 0.1.0
  world: ""
  episodes_done: 0
  episodes_total: 0
  seed: 0
  sim_seed: 0
  selection: ""
  note: "front close: hard_left; right close/tilted_close: slight_left; good: straight; tilted_far: slight_right; far: hard_right"
config:
  decision: every_step
  discount: per_scan
  alpha: 0.1
  gamma: 0.8
  linear_speed: 0.2
  seed: 0
  state:
    right_sector: [245, 335]
    front_sector: [-30, 30]
    diag_sector: [-90, 0]
    left_sector: [45, 135]
    right_bounds: [0.35, 0.45, 0.55, 0.75]
    right_bounds_front_close: []
    front_bounds: [0.5, 0.75]
    front_width: 0
    diag_bound: 0.5
    left_bound: 0.75
    heading_bounds: []
    heading_sector: [230, 310]
    heading_max_range: 1.2
    heading_min_points: 6
    heading_fit_radius: 0
    heading_when_front_close: true
    previous_action: false
  actions:
    hard_left: 1.5707963267948966
    slight_left: 0.7853981633974483
    straight: 0
    slight_right: -0.7853981633974483
    hard_right: -1.5707963267948966
  reward:
    desired_distance: 0.5
    band: 0.1
    in_band_reward: 5
    sine_amplitude: 5
    sine_offset: 0.5
    sine_divisor: 6
    front_weight: 1
    mirror_close: false
    graded: false
    clearance: 0
    clearance_weight: 0
    hard_turn_weight: 0.5
    collision_reward: -5
  exploration:
    epsilon_start: 0.9
    epsilon_end: 0.1
    temperature: 10
  episode:
    end_on_collision: true
    stuck_time: 30
    time_limit: 120
    good_band: 0.05
  training:
    episodes: 2000
    select_every: 0
    select_margin: 0.03
    world: ""
    select_worlds: ""
    randomise:
      {}
  scan_rate: 10
  model: waffle_pi
  hand_written:
    {}
actions: [hard_left, slight_left, straight, slight_right, hard_right]
states:
  - index: 0
    label: right=close front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 1
    label: right=close front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 2
    label: right=close front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 3
    label: right=close front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 4
    label: right=close front=medium diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 5
    label: right=close front=medium diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 6
    label: right=close front=medium diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 7
    label: right=close front=medium diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 8
    label: right=close front=far diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 9
    label: right=close front=far diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 10
    label: right=close front=far diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 11
    label: right=close front=far diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 12
    label: right=tilted_close front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 13
    label: right=tilted_close front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 14
    label: right=tilted_close front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 15
    label: right=tilted_close front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 16
    label: right=tilted_close front=medium diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 17
    label: right=tilted_close front=medium diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 18
    label: right=tilted_close front=medium diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 19
    label: right=tilted_close front=medium diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 20
    label: right=tilted_close front=far diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 21
    label: right=tilted_close front=far diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 22
    label: right=tilted_close front=far diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 23
    label: right=tilted_close front=far diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 24
    label: right=good front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 25
    label: right=good front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 26
    label: right=good front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 27
    label: right=good front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 28
    label: right=good front=medium diag=close left=close
    q: [0, 0, 1, 0, 0]
  - index: 29
    label: right=good front=medium diag=close left=far
    q: [0, 0, 1, 0, 0]
  - index: 30
    label: right=good front=medium diag=far left=close
    q: [0, 0, 1, 0, 0]
  - index: 31
    label: right=good front=medium diag=far left=far
    q: [0, 0, 1, 0, 0]
  - index: 32
    label: right=good front=far diag=close left=close
    q: [0, 0, 1, 0, 0]
  - index: 33
    label: right=good front=far diag=close left=far
    q: [0, 0, 1, 0, 0]
  - index: 34
    label: right=good front=far diag=far left=close
    q: [0, 0, 1, 0, 0]
  - index: 35
    label: right=good front=far diag=far left=far
    q: [0, 0, 1, 0, 0]
  - index: 36
    label: right=tilted_far front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 37
    label: right=tilted_far front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 38
    label: right=tilted_far front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 39
    label: right=tilted_far front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 40
    label: right=tilted_far front=medium diag=close left=close
    q: [0, 0, 0, 1, 0]
  - index: 41
    label: right=tilted_far front=medium diag=close left=far
    q: [0, 0, 0, 1, 0]
  - index: 42
    label: right=tilted_far front=medium diag=far left=close
    q: [0, 0, 0, 1, 0]
  - index: 43
    label: right=tilted_far front=medium diag=far left=far
    q: [0, 0, 0, 1, 0]
  - index: 44
    label: right=tilted_far front=far diag=close left=close
    q: [0, 0, 0, 1, 0]
  - index: 45
    label: right=tilted_far front=far diag=close left=far
    q: [0, 0, 0, 1, 0]
  - index: 46
    label: right=tilted_far front=far diag=far left=close
    q: [0, 0, 0, 1, 0]
  - index: 47
    label: right=tilted_far front=far diag=far left=far
    q: [0, 0, 0, 1, 0]
  - index: 48
    label: right=far front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 49
    label: right=far front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 50
    label: right=far front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 51
    label: right=far front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 52
    label: right=far front=medium diag=close left=close
    q: [0, 0, 0, 0, 1]
  - index: 53
    label: right=far front=medium diag=close left=far
    q: [0, 0, 0, 0, 1]
  - index: 54
    label: right=far front=medium diag=far left=close
    q: [0, 0, 0, 0, 1]
  - index: 55
    label: right=far front=medium diag=far left=far
    q: [0, 0, 0, 0, 1]
  - index: 56
    label: right=far front=far diag=close left=close
    q: [0, 0, 0, 0, 1]
  - index: 57
    label: right=far front=far diag=close left=far
    q: [0, 0, 0, 0, 1]
  - index: 58
    label: right=far front=far diag=far left=close
    q: [0, 0, 0, 0, 1]
  - index: 59
    label: right=far front=far diag=far left=far
    q: [0, 0, 0, 0, 1]
