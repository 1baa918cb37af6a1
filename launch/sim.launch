<!-- The ODE simulator alone (docs/nodes.md). Relative names only: include it inside a <group ns>
     with <remap from="/clock" to="clock"/> to run several simulators on one master.
     roslaunch wallfollow_rl sim.launch world:=paper lockstep:=true rviz:=true -->
<launch>
  <arg name="world" default="paper" doc="a world name in worlds/ (paper, straight, u_turn, ...) or a path to a world file (preset: training_preset's training.world, else paper)"/>
  <arg name="seed" default="1" doc="seed of the scan noise, odometry noise and random starts"/>
  <arg name="lockstep" default="false" doc="true: wait for cmd_vel after every scan, then advance one period as fast as possible"/>
  <arg name="rviz" default="false" doc="true: RViz with config/wallfollow.rviz (walls, robot model, scan, trail, the learner's step)"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL waffle_pi)" doc="the TurtleBot3 simulated: burger | waffle_pi (body, scanner mount, speed limits; default $TURTLEBOT3_MODEL, else waffle_pi)"/>
  <arg name="description" default="true" doc="true: robot_description (urdf/MODEL.urdf) and robot_state_publisher, for base_link and the robot model in RViz"/>
  <arg name="noise" default="true" doc="LDS-01 range noise"/>
  <arg name="scan_rate" default="preset" doc="Hz; one control period per scan (the real LDS-01 spins at 5 Hz; preset: training_preset's training.conditions.scan_rate, else 10)"/>
  <arg name="real_time_factor" default="1.0" doc="real-time mode only; 0 = as fast as possible"/>
  <arg name="training_preset" default="none" doc="a preset file: its training.world for world:=preset, and its training.randomise for each randomise_* left at preset (train.launch passes its preset; none: no preset)"/>
  <arg name="training_randomise" default="true" doc="false: training_preset's training.randomise is not drawn"/>
  <arg name="start" default="first" doc="initial start pose name (first: the world's first)"/>
  <arg name="no_return" default="zero" doc="zero (the real driver) or inf (REP-117)"/>
  <arg name="use_sim_time" default="true" doc="sets /use_sim_time for every node on this master"/>
  <arg name="publish_tf" default="true" doc="odom -> base_footprint, map -> odom and the static base_scan mount on /tf"/>
  <arg name="publish_map_tf" default="true" doc="map -> odom (the world frame; false where amcl or gmapping publishes it)"/>
  <arg name="frame_prefix" default="none" doc="prepended to every frame id, e.g. robot1/ when several simulators share /tf (none: no prefix)"/>
  <arg name="record" default="false" doc="true: a bag_recorder records the run (record.launch): nothing is published before it listens, nothing is dropped, and the simulator reports its message counts to it"/>
  <arg name="odom_noise" default="0.0" doc="relative std. dev. of odometry increments (translation and rotation)"/>
  <arg name="latency" default="preset" doc="s (0..1): a cmd_vel acts this long after it arrives, in simulated time (docs/real_robot.md; preset: training_preset's training.conditions.latency, else 0)"/>
  <arg name="accel_limits" default="preset" doc="true: the Waffle Pi's acceleration limits, 2.5 m/s^2 and 3.2 rad/s^2 (preset: training_preset's training.conditions.accel_limits, else false)"/>
  <arg name="dropout" default="preset" doc="share of beams (0..1) that read no return (preset: training_preset's training.conditions.dropout, else 0)"/>
  <arg name="randomise_latency" default="preset" doc="MIN,MAX: draw the latency (s) at every reset (preset: as training_preset's training.randomise says, else the fixed latency)"/>
  <arg name="randomise_dropout" default="preset" doc="MIN,MAX: draw the dropout share at every reset (preset: as training_preset's training.randomise says, else the fixed dropout)"/>
  <arg name="randomise_scan_rate" default="preset" doc="MIN,MAX: draw the scan rate (Hz) at every reset (preset: as training_preset's training.randomise says, else the fixed scan_rate)"/>
  <arg name="randomise_accel_limits" default="-1" doc="chance (0..1) that a reset turns the acceleration limits on (negative: not drawn)"/>
  <arg name="nodelet" default="false" doc="true: the simulator as a nodelet (wallfollow_rl/Simulator) in the manager `manager`"/>
  <arg name="manager" default="none" doc="nodelet mode: the nodelet manager to load into (none: one of its own, simulator_manager)"/>
  <arg name="collision_lead" default="config" doc="wall s between a collision message and the next scan (config: config/simulator.yaml's); 0 only with the controller in the same manager, where messages arrive in publishing order"/>
  <arg name="loop_group" default="none" doc="nodelet mode, lockstep: the loop group whose thread runs the simulator's loop, in turn with the other members' (docs/nodes.md, One thread); none: a thread of its own"/>
  <!-- An empty value means the same as the word default of the argument (none, preset, first, config). -->
  <arg name="own_manager" value="$(eval arg('manager') in ('', 'none'))"/>
  <arg name="manager_name" value="$(eval 'simulator_manager' if arg('own_manager') else arg('manager'))"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <node if="$(eval arg('nodelet') and arg('own_manager'))" pkg="nodelet" type="nodelet" name="simulator_manager" clear_params="true" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="1"/>
  </node>
  <!-- The same node name and parameters either way; a nodelet is loaded by a `nodelet load` process. -->
  <node pkg="$(eval 'nodelet' if arg('nodelet') else 'wallfollow_rl')" type="$(eval 'nodelet' if arg('nodelet') else 'simulator')"
        args="$(eval ('load wallfollow_rl/Simulator ' + arg('manager_name')) if arg('nodelet') else '')"
        name="simulator" clear_params="true" output="screen" required="true">
    <rosparam command="load" file="$(find wallfollow_rl)/config/simulator.yaml"/>
    <param name="world" value="$(eval '' if arg('world') in ('', 'preset') else arg('world'))"/>
    <param name="training_preset" value="$(eval '' if arg('training_preset') in ('', 'none') else arg('training_preset'))"/>
    <param name="training_randomise" value="$(arg training_randomise)"/>
    <param name="worlds_dir" value="$(find wallfollow_rl)/worlds"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <param name="start" value="$(eval '' if arg('start') in ('', 'first') else arg('start'))"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="noise" value="$(arg noise)"/>
    <param unless="$(eval arg('scan_rate') in ('', 'preset'))" name="scan_rate" type="double" value="$(arg scan_rate)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="no_return" value="$(arg no_return)"/>
    <param name="model" value="$(arg model)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <param name="publish_map_tf" value="$(arg publish_map_tf)"/>
    <param name="frame_prefix" value="$(eval '' if arg('frame_prefix') in ('', 'none') else arg('frame_prefix'))"/>
    <param name="odom_noise_linear" value="$(arg odom_noise)"/>
    <param name="odom_noise_angular" value="$(arg odom_noise)"/>
    <param name="record" value="$(arg record)"/>
    <param unless="$(eval arg('latency') in ('', 'preset'))" name="latency" type="double" value="$(arg latency)"/>
    <param unless="$(eval arg('accel_limits') in ('', 'preset'))" name="accel_limits" type="bool" value="$(arg accel_limits)"/>
    <param unless="$(eval arg('dropout') in ('', 'preset'))" name="dropout" type="double" value="$(arg dropout)"/>
    <param name="randomise_latency" type="str" value="$(eval '' if arg('randomise_latency') in ('', 'preset') else arg('randomise_latency'))"/>
    <param name="randomise_dropout" type="str" value="$(eval '' if arg('randomise_dropout') in ('', 'preset') else arg('randomise_dropout'))"/>
    <param name="randomise_scan_rate" type="str" value="$(eval '' if arg('randomise_scan_rate') in ('', 'preset') else arg('randomise_scan_rate'))"/>
    <param name="randomise_accel_limits" type="double" value="$(arg randomise_accel_limits)"/>
    <param unless="$(eval arg('collision_lead') in ('', 'config'))" name="collision_lead" value="$(arg collision_lead)"/>
    <param unless="$(eval arg('loop_group') in ('', 'none'))" name="loop_group" value="$(arg loop_group)"/>
  </node>

  <include if="$(arg description)" file="$(find wallfollow_rl)/launch/description.launch">
    <arg name="model" value="$(arg model)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find wallfollow_rl)/config/wallfollow.rviz"/>
</launch>
