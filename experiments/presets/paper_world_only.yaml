# The previous release's recipe: the package default trained on paper.yaml alone, at 10 Hz.

# How train.launch and train_fast train this preset unless told.
training:
  episodes: 3000
  select_every: 100
  select_margin: 0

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
