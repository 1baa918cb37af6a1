<!-- Drive a real TurtleBot3 from a learned table (docs/real_robot.md): the learner in run mode, the
     robot's `scan` in, `cmd_vel` out, wall time (no simulator, no /clock). Start the robot's bringup
     first (on the robot: roslaunch turtlebot3_bringup turtlebot3_robot.launch), then, on the robot
     or a PC on its master:
       roslaunch wallfollow_rl robot.launch q_table:=/tmp/tb3/q_table.yaml
     Safety: no scan for scan_timeout s, or a scan with fewer than min_scan_returns returns, stops
     the robot (zero cmd_vel); Ctrl-C sends one zero cmd_vel. -->
<launch>
  <arg name="q_table" doc="the Q-table YAML to drive from (required: no learned table ships with the package; train it at the scanner's rate: scan_rate:=5)"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL waffle_pi)" doc="burger | waffle_pi (default $TURTLEBOT3_MODEL, else waffle_pi): the body for the speed-limit check and the robot model"/>
  <arg name="scan" default="scan" doc="the laser scan topic (the LDS-01 at 5 Hz)"/>
  <arg name="cmd_vel" default="cmd_vel" doc="the velocity command topic"/>
  <arg name="scan_timeout" default="1.0" doc="wall s without a scan before the robot is stopped (5 scans of the LDS-01)"/>
  <arg name="min_scan_returns" default="3" doc="a scan with fewer real returns stops the robot (a covered or failing scanner)"/>
  <arg name="description" default="false" doc="true: this package's robot_description and robot_state_publisher (false when turtlebot3_bringup's turtlebot3_remote.launch runs its own)"/>
  <arg name="open_rviz" default="false" doc="true: RViz (config/wallfollow.rviz, fixed frame odom) with the scan and the learner's step"/>

  <param name="/use_sim_time" value="false"/>

  <node pkg="wallfollow_rl" type="learner" name="learner" output="screen" required="true">
    <param name="mode" value="run"/>
    <param name="q_table" value="$(arg q_table)"/>
    <param name="model" value="$(arg model)"/>
    <param name="scan_rate" value="5.0"/>
    <param name="scan_timeout" value="$(arg scan_timeout)"/>
    <param name="min_scan_returns" value="$(arg min_scan_returns)"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>

  <include if="$(arg description)" file="$(find wallfollow_rl)/launch/description.launch">
    <arg name="model" value="$(arg model)"/>
  </include>
  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find wallfollow_rl)/config/wallfollow.rviz -f odom"/>
</launch>
