# The 60-state set-up (the package default before the heading preset options; docs/results.md
# measures it): the paper's state space, actions, reward and exploration, with these changes, each
# backed by an experiment in docs/results.md ("Why the 60-state set-up has its defaults"). The
# watched-state diagnostic (the paper's Figures 3-4) exists only in this state space and the
# paper's.
# - decide only when the discrete state changes, with one update over the hold (docs/design.md):
#   with an update every 0.1 s the state rarely changes between steps and Q(s, .) converges to
#   nearly the same value for every action;
# - gamma 0.95 per decision instead of 0.8 per 0.1 s scan, a hold's rewards summed undiscounted
#   (discount: per_decision): the horizon then spans about 20 decisions however long each is
#   held, long enough to tie the offset held in a corridor to the U-turn at its end
#   (discount: per_scan discounts per scan; gamma 0.95 is then a 2 s horizon);
# - a crash reward of -100 (the paper is silent; -5 is lost among the +5 in-band rewards);
# - softmax temperature 100 instead of 10: T sets how random the random branch is relative to the
#   Q-values, and with the two changes above they are some 15 times the paper's (a few hundred
#   instead of about 25 = 5 / (1 - 0.8)). At T = 10 the random branch was as greedy as the greedy
#   branch, every state kept the first action that earned a positive value, and which corridor
#   offset and U-turn a run settled on was luck (13 of 20 seeds passed every behaviour world);
#   at T = 100 (Q / T about 3, as the paper's 25 / 10) 20 of 20 did;
# The right-diagonal close/far bound (the paper gives none) stays at 0.5 m = d_w: there it tells,
# inside the "good" band, whether the wall ahead-right is closing in or falling away, a heading
# cue the other sectors lack. 0.75 m did worse (docs/results.md: 4 of 10 seeds passed all
# behaviours against 6 of 10).
# Keys as in paper.yaml.

# How train.launch and train_fast train this preset unless told (episodes:=, select_every:=;
# --episodes, --select-every): 1000 episodes, the last table (its rows in docs/results.md).
training:
  episodes: 1000
  select_every: 0

decision: on_state_change
discount: per_decision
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
  temperature: 100.0

episode:
  end_on_collision: true
  stuck_time: 30.0
  time_limit: 120.0

sarsa_lambda:
  lambda: 0.9
  replacing_traces: true
