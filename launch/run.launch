<!-- Drive greedily from a saved Q-table in the simulator (SPEC §3.1, §7). On a real TurtleBot3 run
     only the learner: rosrun wallfollow_rl learner _mode:=run _q_table:=FILE (scan in, cmd_vel out).
     roslaunch wallfollow_rl run.launch q_table:=$(rospack find wallfollow_rl)/config/hand_table.yaml -->
<launch>
  <arg name="q_table" doc="the Q-table YAML to drive from"/>
  <arg name="world" default="paper" doc="a world name in worlds/ or a path to a world file"/>
  <arg name="start" default="" doc="start pose name; empty = the world's first"/>
  <arg name="lockstep" default="false" doc="false: real time (a demo); true: as fast as possible"/>
  <arg name="record" default="false" doc="true: rosbag record of the run"/>
  <arg name="bag" default="run" doc="bag name prefix (relative: from the current directory)"/>
  <arg name="seed" default="1"/>
  <arg name="rviz" default="false"/>

  <include file="$(find wallfollow_rl)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start" value="$(arg start)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>

  <node pkg="wallfollow_rl" type="learner" name="learner" output="screen" required="true">
    <param name="mode" value="run"/>
    <param name="q_table" value="$(arg q_table)"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
  </node>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-o $(optenv PWD)/$(arg bag) scan odom cmd_vel ground_truth collision /clock /tf /tf_static"/>
</launch>
