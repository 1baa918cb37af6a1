# Parameters of the `simulator` node (private, ~name), with their defaults. sim.launch loads this
# file and then sets the ones its arguments control (world, seed, lockstep, noise, scan_rate,
# real_time_factor, start, model, no_return, publish_tf, publish_map_tf, frame_prefix, odom noise,
# record).

# World: a bare name is looked up in worlds_dir (sim.launch sets it to the package's worlds/);
# anything with a '/' or '.' is a path, relative to launch_dir (sim.launch: the user's $PWD).
world: paper
start: ""                  # initial start pose name; "" = the world's first

# Robot: the TurtleBot3 model, burger | waffle_pi (footprint, mass, wheels, speed limits, scanner
# mount; docs/real_robot.md). sim.launch model:= sets it ($TURTLEBOT3_MODEL, else waffle_pi).
model: waffle_pi

# Time. Real time: the simulation runs at real_time_factor x wall time (0 = as fast as possible).
# Lockstep: after each scan wait for the next cmd_vel, then advance one period (1/scan_rate).
lockstep: false
# scan_rate: 10.0          # Hz, (0, 1000]; the paper's step is 0.1 s, the real LDS-01 spins at 5 Hz
                           # (unset here, as latency, accel_limits and dropout below: see there)
real_time_factor: 1.0
physics_substeps: 10       # ODE steps per period, [1, 1000]
cmd_timeout: 0.5           # s (simulated) after which a command stops the robot; <= 0 disables
lockstep_warn_after: 5.0   # s (wall) without cmd_vel before the lockstep "no cmd_vel" warning
collision_lead: 0.002      # s (wall) between a collision message and the next scan, in lockstep
lockstep_clock_rate: 100.0 # Hz (wall) of /clock in lockstep, >= 0 (0 = every step); every step when recording

# LDS-01: sigma = accuracy / 3 (15 mm under 0.5 m, 5 % beyond; see lds_model.hpp).
noise: true
seed: 1                    # random starts and odometry noise; the scan noise uses seed + 1
no_return: zero            # zero (what the real driver publishes) | inf (REP-117)

# Sim-to-real (docs/real_robot.md); the defaults are the ideal robot. Left unset here (the node's
# defaults are these values) so that a training's preset can hold them: each one not set is
# training_preset's training.conditions value, else the default; sim.launch sets those given.
# latency: 0.0             # s, [0, 1]: a cmd_vel acts this long after it arrives (in simulated time)
# accel_limits: false      # true: wheel speeds ramp at most 2.5 m/s^2 and 3.2 rad/s^2 (the Waffle Pi's)
# dropout: 0.0             # share of beams, [0, 1], that read no return (seeded from seed + 1)
# Domain randomisation: drawn afresh at every reset (the reset service) from a generator seeded
# from seed; "MIN,MAX" draws uniformly, "" keeps the fixed value above.
randomise_latency: ""      # s, within [0, 1]
randomise_dropout: ""      # share, within [0, 1]
randomise_scan_rate: ""    # Hz, within (0, 1000]
randomise_accel_limits: -1.0  # chance (0..1) of an episode with the acceleration limits; < 0: not drawn

# Odometry: relative std. dev. of each substep's translation and rotation increment.
odom_noise_linear: 0.0
odom_noise_angular: 0.0

# tf and RViz.
publish_tf: true           # odom -> base_footprint, static base_footprint -> base_scan
publish_map_tf: true       # map -> odom (the ground-truth correction), so RViz shows walls with the robot
frame_prefix: ""           # prepended to every frame id, for several robots on one /tf
trail_length: 2000         # points of the trail marker (0 = none)
marker_rate: 10.0          # Hz (wall) of robot and trail markers, only while someone subscribes

# Recording (record.launch): wait for bag_recorder, unbounded queues, leave once the bag has everything.
record: false

# Nodelets, lockstep: the loop group whose thread runs the loop in turn with the other members'
# (docs/nodes.md, "One thread"); train.launch nodelet:=true sets "train". Empty: a thread of its own.
loop_group: ""
