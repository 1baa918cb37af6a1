# The package default. What it adds to the 60-state set-up (config/sixty_states.yaml, whose comments
# below still apply) is chosen on paper.yaml and 20 generated validation worlds against the PD
# baseline (docs/state_and_reward.md: scripts/world_suite.py): a heading feature (the PD's bearing
# of the nearest wall point), the front read in the lane ahead and "close" from 0.6 m, a reward
# whose optimum is d_w itself, a hard left at the robot's limit and gentler slight turns. The
# package default table is this preset trained for 3000 episodes with checkpoint selection, the
# most crash-free checkpoint winning, which is what `training` below makes the launch files and
# train_fast do unless told:
#   rosrun wallfollow_rl train_fast --out DIR
#   roslaunch wallfollow_rl train.launch out:=DIR   (the same table)
# (docs/results.md, 20 held-out worlds and paper.yaml, 10 seeds: 99.8 % of the unseen worlds'
# starts driven 300 s without a collision, 85.7 % of the time in band, 0.030 m mean error, where
# the PD keeps 86.4 % and 0.026 m; every start of paper.yaml crash-free and lapped, 88.6 % in
# band; all five behaviour worlds for 10 of 10 seeds). Finer right bins, five heading bins, slight
# turns at 0.3 rad/s, seven actions, a narrower front sector, a wider lane and a gentler hard
# right were tried and did not do better (docs/results.md).
# The watched-state ratios do not exist in this state space (180 states).
#
# From the 60-state set-up:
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

# How train.launch and train_fast train this preset unless told (episodes:=, select_every:=,
# select_margin:=; --episodes, --select-every, --select-margin): the package default's recipe, 3000 episodes and the best of the
# checkpoints every 100 episodes from episode 1500 on 20 generated worlds (docs/results.md; the last
# table of 2000 episodes drove 62 % of the unseen worlds' starts without a collision).
# The margin 0: the most crash-free checkpoint wins (with the bearing below the checkpoints differ
# little in tracking, and a margin of 3 % cost crash-free starts: 96.8 % of the validation starts
# against 99.1 %, docs/results.md).
training:
  episodes: 3000
  select_every: 100
  select_margin: 0

decision: on_state_change
discount: per_decision
alpha: 0.1
gamma: 0.95
linear_speed: 0.2

state:
  diag_bound: 0.5
  # Front "close" from 0.6 m instead of the paper's 0.5: a hard left (0.11 m radius at 0.2 m/s)
  # begun at 0.5 m from the wall ahead ends an inside corner 0.39 m from the new wall, most of the
  # tables' error before; begun at 0.6 m, near d_w (the PD baseline turns at 0.62 m).
  front_bounds: [0.6, 0.75]
  # The front read in the lane ahead, 0.4 m wide (the robot's 0.31 m and 5 cm either side): only
  # what the robot would drive into if it held its heading. The +-30 degree sector's edge read the
  # followed wall as "medium" whenever the robot headed a few degrees into it, and the free end of
  # the wall at a dead end's mouth, beside the lane, as "close": the turn away from it took some
  # tables round that end instead of into the dead end (docs/results.md: with the sector, 5 of 221
  # passes of paper.yaml's dead end skipped it and seed 7 lapped from 6 of 8 starts; with the lane
  # none of 220, and 85.7 % in band and 0.030 m on the validation worlds instead of 83.5 % and
  # 0.033 m; a 0.6 m lane tracked no better than the sector).
  front_width: 0.4
  # The right wall's angle from a line fitted to the right-side returns: away / parallel / toward
  # at +-10 degrees (the bearing term a PD wall follower needs; without it no PD gain setting keeps
  # 30 % in band). Not when the front is close: there the answer is to turn left whatever the angle,
  # and splitting those rare states three ways left them unlearned (U-turn crashes).
  heading_bounds: [-10.0, 10.0]
  heading_when_front_close: false
  # The heading is the PD baseline's bearing: the direction of the nearest point of the wall segment
  # within 0.3 m of the nearest return, not the line through the whole sector. Round the free end of
  # a wall stub the line read "away" while the robot closed in on the stub's side, and the tables
  # passed stub ends 0.3 m off; with the bearing they circle the end at about d_w (docs/results.md:
  # with the front bound below, 83.5 % in band and 0.033 m on the validation worlds instead of
  # 74.7 % and 0.043 m).
  heading_fit_radius: 0.3

actions:
  # The TurtleBot3's limit instead of the paper's pi/2: the 1-tile U-turn fits from d_w without the
  # corridor offset the 60-state tables learn (with pi/2 and the reward below, every start crashed
  # there).
  hard_left: 1.82
  # Gentler slight turns than the paper's pi/4: with pi/4, 3 of 10 seeds' tables sometimes (13 of
  # 220 passes) swung left off the east wall of paper.yaml at the mouth of its dead end and went
  # round the outside of it, so that those starts drove no lap; at 0.4 rad/s 1 pass of 220 did, and
  # every seed laps from every start (docs/results.md). 0.3 rad/s tracked worse, and two extra
  # gentle actions beside the five learned far worse in 3000 episodes.
  slight_left: 0.4
  slight_right: -0.4

reward:
  collision_reward: -100.0
  # Tracking d_w, not riding the band's edge: the in-band reward highest at d_w (graded), too close
  # costing what as far too far costs (mirror_close), and no pay for open space ahead outside the
  # band (front_weight 0: with it, 0.39 m next to a long free front paid about what 0.45 m pays).
  graded: true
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
