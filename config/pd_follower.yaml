# The PD wall-follower baseline (src/core/evaluation/pd_wall_follower.cpp explains the control law).
# Loaded into the pd_follower node's private namespace by evaluate.launch; every key is optional.
linear_speed: 0.2            # m/s, the learner's constant speed
wall_distance: 0.5           # m, d_w
kp: 7.2                      # rad/s per m of distance error (omega^2 / v, omega = 1.2 rad/s)
kd: 2.4                      # rad/s per rad of bearing (2 zeta omega, zeta = 1)
max_angular: 1.82            # rad/s, the TurtleBot3 limit
front_turn_distance: 0.62    # m: hard left when the front [-20, 20] deg is nearer
lost_distance: 1.0           # m: no right return nearer -> the wall is lost, arc right
search_radius: 0.5           # m: radius of that arc
fit_radius: 0.3              # m: returns this close to the nearest right return form the wall
corridor_left: 0.65          # m: a left wall nearer than this means a corridor ...
corridor_wall_distance: 0.47 # m: ... where the target moves right, leaving the U-turn a margin
