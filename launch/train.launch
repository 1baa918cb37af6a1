<!-- Train a Q-table: the simulator and the learner (docs/nodes.md). Ends by itself when training ends,
     with q_table.yaml, checkpoint.yaml and episodes.csv in `out`.
     roslaunch wallfollow_rl train.launch algorithm:=sarsa episodes:=15 world:=paper seed:=7 lockstep:=true out:=/tmp/run1
     Relative names only: include it inside a <group ns> (with /clock remapped) to run several. -->
<launch>
  <arg name="algorithm" default="sarsa_lambda" doc="an update-strategy plugin, this package's or another's: rosrun wallfollow_rl train_fast --list-algorithms lists them"/>
  <arg name="episodes" default="preset" doc="episodes to train (preset: the preset's training.episodes: the default preset's 3000, the paper's 1000)"/>
  <arg name="world" default="preset" doc="a world name in worlds/ or a path to a world file (preset: the preset's training.world, the default preset's worlds/training.yaml; else paper)"/>
  <arg name="seed" default="1" doc="seed of the learner and the simulator"/>
  <arg name="lockstep" default="true" doc="true: one period per command, as fast as the CPU allows (deterministic)"/>
  <arg name="out" default="out" doc="output directory (relative: from the current directory)"/>
  <arg name="record" default="false" doc="true: record the run into out/, losing nothing (see record.launch, docs/rosbag.md)"/>
  <arg name="record_profile" default="full" doc="full | learning (no scans, odom, tf: much smaller)"/>
  <arg name="split_size" default="1024" doc="MB per bag part (0: one file)"/>
  <arg name="preset" default="default" doc="default | paper (config/NAME.yaml) or a path to a preset YAML"/>
  <arg name="resume" default="false" doc="true: continue from out/checkpoint.yaml, epsilon schedule included"/>
  <arg name="checkpoint_every" default="50" doc="episodes between checkpoints (0: only at the end)"/>
  <arg name="start_selection" default="cycle" doc="cycle through the world's start poses, or random (seeded)"/>
  <arg name="q_table" default="none" doc="a table to start from (none: an empty one)"/>
  <arg name="rviz" default="false" doc="true: RViz with config/wallfollow.rviz (the robot, the scan and the learner's step)"/>
  <arg name="noise" default="true" doc="LDS-01 range noise"/>
  <arg name="scan_rate" default="preset" doc="Hz: scans and decisions per second (the real LDS-01 spins at 5 Hz; docs/real_robot.md); the selection's simulators too (preset: the preset's training.conditions.scan_rate, else 10; set, it is not drawn)"/>
  <arg name="latency" default="preset" doc="s (0..1): scan-to-command latency (docs/real_robot.md); the selection's simulators too (preset: the preset's training.conditions.latency, else 0)"/>
  <arg name="accel_limits" default="preset" doc="true: the Waffle Pi's acceleration limits; the selection's simulators too (preset: the preset's training.conditions.accel_limits, else false)"/>
  <arg name="dropout" default="preset" doc="share of beams (0..1) that read no return; the selection's simulators too (preset: the preset's training.conditions.dropout, else 0)"/>
  <arg name="randomise" default="true" doc="false: no condition is drawn per episode from the preset's training.randomise (the randomise_* arguments still draw, training.conditions still hold); e.g. a fixed 10 Hz"/>
  <arg name="randomise_latency" default="preset" doc="MIN,MAX: draw the latency (s) at every episode's reset (train_fast --randomise-latency; preset: as the preset's training.randomise says, else the fixed latency)"/>
  <arg name="randomise_dropout" default="preset" doc="MIN,MAX: draw the dropout share at every episode's reset (preset: as the preset's training.randomise says)"/>
  <arg name="randomise_scan_rate" default="preset" doc="MIN,MAX: draw the scan rate (Hz) at every episode's reset (preset: as the preset's training.randomise says; the default preset's 5,10)"/>
  <arg name="randomise_accel_limits" default="-1" doc="chance (0..1) of an episode with the acceleration limits (negative: not drawn)"/>
  <!-- Optional overrides of the preset (preset, or empty: the preset's value; docs/nodes.md, Launch arguments). -->
  <arg name="decision" default="preset" doc="every_step | on_state_change (preset: the preset's)"/>
  <arg name="discount" default="preset" doc="per_scan | per_decision: how a held action is discounted (preset: the preset's)"/>
  <arg name="alpha" default="preset" doc="learning rate (preset: the preset's)"/>
  <arg name="gamma" default="preset" doc="discount factor (preset: the preset's)"/>
  <arg name="collision_reward" default="preset" doc="reward of a collision (preset: the preset's)"/>
  <arg name="select_every" default="preset" doc="checkpoint selection (docs/state_and_reward.md): every N episodes from select_from on, keep the table; at the end the best on select_worlds becomes q_table.yaml, the last q_table_last.yaml (0: none; preset: the preset's training.select_every, the default preset's 100; fewer than two checkpoints: none)"/>
  <arg name="select_from" default="-1" doc="first episode a checkpoint may be chosen from (-1: half the episodes)"/>
  <arg name="select_worlds" default="preset" doc="worlds of the selection: names, paths, dir:DIR, gen:A-B, FAMILY:A-B (preset: the preset's training.select_worlds, else gen:3000-3019)"/>
  <arg name="select_seconds" default="150" doc="simulated seconds of each selection run"/>
  <arg name="select_margin" default="preset" doc="share of the selection starts (0..1): checkpoints at most this many starts short of the most crash-free one compete on time in band (0: the most crash-free wins; preset: the preset's training.select_margin, the default preset's 0, else 0.03)"/>
  <arg name="wait_for_episode_subscriber" default="false" doc="true: training starts only once something subscribes to episode (a monitor that must see every episode)"/>
  <arg name="required" default="true" doc="the launch ends when the learner ends (false: for rostest)"/>
  <arg name="nodelet" default="false" doc="true: simulator and learner as nodelets in one manager (train_manager): messages in-process, without serialization; the same table as lockstep:=true"/>
  <arg name="one_thread" default="true" doc="nodelet mode, lockstep: the simulator's and the learner's loops on one thread (loop group `train`), no thread switch per step (docs/nodes.md, One thread); false: a thread each"/>
  <!-- Computed (not listed by roslaunch's ros-args option, which lists only arguments whose value is
       empty): the loop group of nodelet:=true one_thread:=true lockstep:=true, else none. -->
  <arg name="loop_group" value="$(eval 'train' if (arg('nodelet') and arg('one_thread') and arg('lockstep')) else 'none')"/>

  <arg name="preset_file" value="$(eval arg('preset') if ('/' in str(arg('preset')) or str(arg('preset')).endswith('.yaml')) else find('wallfollow_rl') + '/config/' + str(arg('preset')) + '.yaml')"/>

  <arg name="out_dir" value="$(eval arg('out') if str(arg('out')).startswith('/') else env('PWD') + '/' + str(arg('out')))"/>

  <!-- In one manager a contact message is queued for the learner before its scan is published, so
       neither side waits for it (collision_lead, collision_wait 0): the same steps, less wall time. -->
  <node if="$(arg nodelet)" pkg="nodelet" type="nodelet" name="train_manager" clear_params="true" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="1"/>
  </node>

  <include file="$(find wallfollow_rl)/launch/sim.launch">
    <arg name="nodelet" value="$(arg nodelet)"/>
    <arg name="manager" value="train_manager"/>
    <arg if="$(arg nodelet)" name="collision_lead" value="0"/>
    <arg name="loop_group" value="$(arg loop_group)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="training_preset" value="$(arg preset_file)"/>
    <arg name="training_randomise" value="$(arg randomise)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="scan_rate" value="$(arg scan_rate)"/>
    <arg name="latency" value="$(arg latency)"/>
    <arg name="accel_limits" value="$(arg accel_limits)"/>
    <arg name="dropout" value="$(arg dropout)"/>
    <arg name="randomise_latency" value="$(arg randomise_latency)"/>
    <arg name="randomise_dropout" value="$(arg randomise_dropout)"/>
    <arg name="randomise_scan_rate" value="$(arg randomise_scan_rate)"/>
    <arg name="randomise_accel_limits" value="$(arg randomise_accel_limits)"/>
  </include>

  <!-- Nodelet mode: the learner's `nodelet load` process ends when training does; its status is
       ~exit_status (launch_checked.py reads it). -->
  <node pkg="$(eval 'nodelet' if arg('nodelet') else 'wallfollow_rl')" type="$(eval 'nodelet' if arg('nodelet') else 'learner')"
        args="$(eval 'load wallfollow_rl/Learner train_manager' if arg('nodelet') else '')"
        name="learner" clear_params="true" output="screen" required="$(arg required)">
    <param name="preset" value="$(arg preset_file)"/>
    <param name="mode" value="train"/>
    <param name="algorithm" value="$(arg algorithm)"/>
    <param unless="$(eval arg('episodes') in ('', 'preset'))" name="episodes" value="$(arg episodes)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="sim_seed" value="$(arg seed)"/>
    <param name="world" value="$(eval '' if arg('world') in ('', 'preset') else arg('world'))"/>
    <param name="worlds_dir" value="$(find wallfollow_rl)/worlds"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <param name="out" value="$(arg out_dir)"/>
    <param name="q_table" value="$(eval '' if arg('q_table') in ('', 'none') else arg('q_table'))"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="checkpoint_every" value="$(arg checkpoint_every)"/>
    <param name="start_selection" value="$(arg start_selection)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="watched_states" value="$(find wallfollow_rl)/config/watched_states.yaml"/>
    <!-- Recording: no step before the recorder listens, so the bag holds every transition. -->
    <param name="wait_for_recorder" value="$(arg record)"/>
    <param name="wait_for_episode_subscriber" value="$(arg wait_for_episode_subscriber)"/>
    <param unless="$(eval arg('select_every') in ('', 'preset'))" name="select_every" value="$(arg select_every)"/>
    <param name="select_from" value="$(arg select_from)"/>
    <param name="select_worlds" value="$(eval '' if arg('select_worlds') in ('', 'preset') else arg('select_worlds'))"/>
    <param name="select_seconds" value="$(arg select_seconds)"/>
    <param unless="$(eval arg('select_margin') in ('', 'preset'))" name="select_margin" value="$(arg select_margin)"/>
    <!-- The simulator's, for the selection's in-process simulators. -->
    <param name="noise" value="$(arg noise)"/>
    <param unless="$(eval arg('scan_rate') in ('', 'preset'))" name="scan_rate" type="double" value="$(arg scan_rate)"/>
    <param unless="$(eval arg('latency') in ('', 'preset'))" name="latency" type="double" value="$(arg latency)"/>
    <param unless="$(eval arg('accel_limits') in ('', 'preset'))" name="accel_limits" type="bool" value="$(arg accel_limits)"/>
    <param unless="$(eval arg('dropout') in ('', 'preset'))" name="dropout" type="double" value="$(arg dropout)"/>
    <param unless="$(eval arg('decision') in ('', 'preset'))" name="decision" value="$(arg decision)"/>
    <param unless="$(eval arg('discount') in ('', 'preset'))" name="discount" value="$(arg discount)"/>
    <param unless="$(eval arg('alpha') in ('', 'preset'))" name="alpha" value="$(arg alpha)"/>
    <param unless="$(eval arg('gamma') in ('', 'preset'))" name="gamma" value="$(arg gamma)"/>
    <param unless="$(eval arg('collision_reward') in ('', 'preset'))" name="reward/collision_reward" value="$(arg collision_reward)"/>
    <param if="$(arg nodelet)" name="collision_wait" value="0"/>
    <param if="$(eval arg('loop_group') != 'none')" name="loop_group" value="$(arg loop_group)"/>
  </node>

  <!-- The bag says what run it is: out/train_ALGORITHM_WORLD_seedSEED_0.bag (split parts _1, _2...). -->
  <include if="$(arg record)" file="$(find wallfollow_rl)/launch/record.launch">
    <arg name="name" value="$(eval 'train_' + str(arg('algorithm')).split('/')[-1] + '_' + (str(arg('preset')) if arg('world') in ('', 'preset') else str(arg('world'))).split('/')[-1].replace('.yaml', '') + '_seed' + str(arg('seed')))"/>
    <arg name="out" value="$(arg out_dir)"/>
    <arg name="profile" value="$(arg record_profile)"/>
    <arg name="split_size" value="$(arg split_size)"/>
  </include>
</launch>
