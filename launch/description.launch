<!-- The robot in RViz: robot_description (urdf/MODEL.urdf, this package's) and robot_state_publisher,
     which puts base_link (and the wheels) under base_footprint on /tf_static. Included by sim.launch,
     run.launch (through sim.launch), play.launch and, with description:=true, robot.launch.
     roslaunch wallfollow_rl description.launch model:=burger -->
<launch>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL waffle_pi)" doc="burger | waffle_pi (default: $TURTLEBOT3_MODEL, else waffle_pi)"/>

  <param name="robot_description" textfile="$(find wallfollow_rl)/urdf/$(arg model).urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="10.0"/>
  </node>
</launch>
