# The package default: the 60-state set-up (config/sixty_states.yaml) plus a heading, the front
# read in the lane ahead, a reward whose optimum is d_w and sharper/gentler turns, trained over
# paper.yaml, generated rooms and the six world families at scan rates from 5 to 10 Hz.
# Why each value: docs/design.md and docs/state_and_reward.md; figures: docs/results.md.
#   rosrun wallfollow_rl train_fast --out DIR      (the package default table)
#   roslaunch wallfollow_rl train.launch out:=DIR  (the same table)

# How train.launch and train_fast train this preset unless told.
training:
  episodes: 3000
  select_every: 100          # keep a checkpoint every 100 episodes from 1500 on; they, their mean and
  select_margin: 0.01        # vote are driven on select_worlds, and of those at most 1 % of the starts
  select_robust_to: {latency: 0.1, accel_limits: true}  # short of the safest, the most crash-free with
                             # the robot's 100 ms latency and acceleration limits wins (then band)
  world: training            # worlds/training.yaml: 61 worlds tiled into one (worlds/README.md)
  select_worlds: "paper,gen:3000-3005,polygon:3000-3002,pillars:3000-3002,clutter:3000-3002,furniture:3000-3002,floorplan:3000-3002,curved:3000-3002"
  randomise:
    scan_rate: [5, 10]       # Hz, drawn per episode: one table for the LDS-01's 5 Hz and 10 Hz
  # conditions: {latency: 0.1, accel_limits: true}  # held for training and selection (none here)

decision: on_state_change    # one update per change of the discrete state (semi-Markov)
discount: per_decision
alpha: 0.1
gamma: 0.95
linear_speed: 0.2

state:
  diag_bound: 0.5
  front_bounds: [0.6, 0.75]  # close from 0.6 m: a hard left begun there clears an inside corner
  front_width: 0.4           # the front in a 0.4 m lane ahead (the robot's 0.31 m plus 5 cm a side)
  heading_bounds: [-10.0, 10.0]
  heading_when_front_close: false
  heading_fit_radius: 0.3    # the heading is the PD baseline's bearing of the nearest wall point

actions:
  hard_left: 1.82            # the Waffle Pi's limit: the 1-tile U-turn fits
  slight_left: 0.4
  slight_right: -0.4

reward:
  collision_reward: -100.0
  graded: true               # in-band reward highest at d_w
  mirror_close: true
  front_weight: 0.0

exploration:
  epsilon_start: 0.9
  epsilon_end: 0.1
  temperature: 100.0

episode:
  end_on_collision: true
  stuck_time: 30.0
  time_limit: 120.0

sarsa_lambda:
  lambda: 0.9
  replacing_traces: true
