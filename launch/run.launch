<!-- Drive greedily from a saved Q-table in the simulator (docs/nodes.md). On a real TurtleBot3 run
     only the learner: rosrun wallfollow_rl learner _mode:=run _q_table:=FILE (scan in, cmd_vel out).
     roslaunch wallfollow_rl run.launch q_table:=$(rospack find wallfollow_rl)/config/hand_table.yaml -->
<launch>
  <arg name="q_table" doc="the Q-table YAML to drive from (required: no learned table ships with the package; config/hand_table.yaml is the hand-written baseline)"/>
  <arg name="world" default="paper" doc="a world name in worlds/ or a path to a world file"/>
  <arg name="start" default="first" doc="start pose name (first: the world's first)"/>
  <arg name="lockstep" default="false" doc="false: real time (a demo); true: as fast as possible"/>
  <arg name="record" default="false" doc="true: record the run into a bag, losing nothing (see record.launch, docs/rosbag.md)"/>
  <arg name="bag" default="run" doc="bag name prefix, may hold a directory (relative: from the current directory)"/>
  <arg name="record_profile" default="full" doc="full | learning"/>
  <arg name="split_size" default="1024" doc="MB per bag part (0: one file)"/>
  <arg name="required" default="true" doc="the launch ends when the learner ends"/>
  <arg name="seed" default="1" doc="the simulator's seed (scan noise, odometry noise, random starts)"/>
  <arg name="rviz" default="false" doc="true: RViz with config/wallfollow.rviz"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL waffle_pi)" doc="the TurtleBot3 simulated and driven: burger | waffle_pi (default $TURTLEBOT3_MODEL, else waffle_pi)"/>
  <arg name="scan_rate" default="10.0" doc="Hz: scans and decisions per second (the real LDS-01 spins at 5 Hz; docs/real_robot.md)"/>

  <include file="$(find wallfollow_rl)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start" value="$(arg start)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="scan_rate" value="$(arg scan_rate)"/>
    <arg name="model" value="$(arg model)"/>
  </include>

  <node pkg="wallfollow_rl" type="learner" name="learner" clear_params="true" output="screen" required="$(arg required)">
    <param name="mode" value="run"/>
    <!-- Lockstep: a scan sent twice (one stamp) is answered once; in real time every scan is. -->
    <param name="lockstep" value="$(arg lockstep)"/>
    <!-- Recording: no command before the recorder listens, so the bag holds every step. -->
    <param name="wait_for_recorder" value="$(arg record)"/>
    <param name="q_table" value="$(arg q_table)"/>
    <param name="model" value="$(arg model)"/>
    <param name="scan_rate" value="$(arg scan_rate)"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
  </node>

  <!-- The bag says what run it is: BAG_TABLE_WORLD_DATE-TIME_0.bag, TABLE the table's file name. -->
  <include if="$(arg record)" file="$(find wallfollow_rl)/launch/record.launch">
    <arg name="name" value="$(eval str(arg('bag')).split('/')[-1] + '_' + str(arg('q_table')).split('/')[-1].replace('.yaml', '') + '_' + str(arg('world')).split('/')[-1].replace('.yaml', ''))"/>
    <arg name="out" value="$(eval '/'.join(str(arg('bag')).split('/')[:-1]) or '.')"/>
    <arg name="stamp" value="true"/>
    <arg name="profile" value="$(arg record_profile)"/>
    <arg name="split_size" value="$(arg split_size)"/>
  </include>
</launch>
