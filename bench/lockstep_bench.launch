<!-- Lockstep steps per second over ROS topics: the simulator against a minimal C++ controller.
     roslaunch wallfollow_rl lockstep_bench.launch   (prints "lockstep: N steps in T s = X steps/s") -->
<launch>
  <arg name="steps" default="20000" doc="lockstep steps to time"/>
  <arg name="world" default="paper" doc="a world name in worlds/ or a path"/>
  <include file="$(find wallfollow_rl)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="lockstep" value="true"/>
  </include>
  <node pkg="wallfollow_rl" type="bench_lockstep_controller" name="lockstep_controller" output="screen" required="true">
    <param name="steps" value="$(arg steps)"/>
  </node>
</launch>
