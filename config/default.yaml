# The package default (SPEC §4 calibration): decide only when the discrete state changes, with a
# semi-Markov update over the hold, gamma 0.95 and a crash reward of -100. In a 2D model of the
# paper world this learned crash-free policies where the paper's settings did not. Provisional:
# to be tuned by experiment. Keys as in paper.yaml.

decision: on_state_change
alpha: 0.1
gamma: 0.95
linear_speed: 0.2

state:
  diag_bound: 0.5

reward:
  collision_reward: -100.0

exploration:
  epsilon_start: 0.9
  epsilon_end: 0.1
  temperature: 10.0

episode:
  end_on_collision: true
  stuck_time: 30.0
  time_limit: 120.0

sarsa_lambda:
  lambda: 0.9
  replacing_traces: true
