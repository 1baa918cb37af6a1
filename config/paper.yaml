# The paper's exact settings (its sections II-III; docs/design.md "Presets"). Loaded into the
# learner's private namespace by train.launch (preset:=paper). Every key is optional; a missing one
# keeps the default of the struct it belongs to (include/wallfollow_rl/*.hpp).

# How train.launch and train_fast train this preset unless told (episodes:=, select_every:=;
# --episodes, --select-every): the paper's 1000 episodes (sec. IV), its last table.
training:
  episodes: 1000
  select_every: 0

decision: every_step        # a decision and an update on every scan (paper, sec. III.I)
alpha: 0.1                  # eq. 14
gamma: 0.8                  # eq. 14
linear_speed: 0.2           # m/s, eq. 10

state:                      # eq. 4-8; degrees CCW from straight ahead, distances in m
  right_sector: [245, 335]
  front_sector: [-30, 30]
  diag_sector: [-90, 0]
  left_sector: [45, 135]
  right_bounds: [0.35, 0.45, 0.55, 0.75]
  front_bounds: [0.5, 0.75]
  diag_bound: 0.5           # not in the paper; = d_w (see state_space.hpp)
  left_bound: 0.75

reward:                     # eq. 16-18
  desired_distance: 0.5
  band: 0.1
  in_band_reward: 5.0
  sine_amplitude: 5.0
  sine_offset: 0.5
  sine_divisor: 6.0
  front_weight: 1.0
  mirror_close: false       # the sine as written: for d < 0.5 m it is a reward, not a cost
  hard_turn_weight: 0.5
  collision_reward: -5.0    # the paper is silent; -5 is the size of its other rewards

exploration:                # paper, sec. III.J
  epsilon_start: 0.9
  epsilon_end: 0.1
  temperature: 10.0

episode:                    # paper, sec. III.H: the three end conditions
  end_on_collision: true
  stuck_time: 30.0          # s without a change of the discrete state
  time_limit: 120.0         # s of simulated time
  good_band: 0.05           # statistics only: |d_right - d_w| <= 0.05 m

sarsa_lambda:
  lambda: 0.9
  replacing_traces: true    # false: accumulating traces
