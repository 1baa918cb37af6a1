# One learner step: the transition (s, a, r, s', done). Published once per learner step.
# header.stamp: simulated time of the scan that gave s'.
Header header
uint32 episode
uint32 step                    # 0-based step within the episode
uint16 state                   # index of s in [0, number of states): 60 in the paper's space, 180 in the default
string state_label
uint8 action                   # index of a in [0, 5)
string action_name
float64 reward                 # r = r_ext(s') + r_int(a) (+ collision reward on a crash)
uint16 next_state              # index of s'
string next_state_label
bool done                      # s' is terminal (collision, stuck or time limit)
bool greedy                    # a was the greedy action of the table at the time it was chosen
float64 d_right                # min right-sector range that gave s' (m)
float64 d_front                # min front-sector range that gave s' (m)
