# Statistics of one finished learner episode (also one row of episodes.csv).
# header.stamp: simulated time at which the episode ended.
Header header
uint32 episode                 # 1-based episode number (continues across resumes)
float64 epsilon                # exploration rate used during the episode
uint32 steps                   # decisions taken (one per scan)
float64 sim_time               # simulated duration of the episode (s)
float64 total_reward           # undiscounted sum of rewards
string end_reason              # "collision", "stuck", "time_limit", "shutdown" or "unusable_scan"
float64 distance               # distance travelled (m), integrated from commanded speed and time
float64 good_band_share        # share of steps with the right distance in the good band [0.45, 0.55] m
float64 mean_abs_error         # mean |d_right - d_w| over the steps (m)
string[] watched_actions       # action names, in action order
float64[] watched_ratio        # per action: share of watched-state visits where the greedy action was correct (NaN if none)
uint32[] watched_visits        # per action: number of watched-state visits in the episode
