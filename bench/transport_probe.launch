<!-- The transport limit of lockstep (bench/transport_probe.cpp): a scan, /clock, odom and ground_truth
     out and a Twist back per step, between two nodes that do nothing else.
     roslaunch wallfollow_rl transport_probe.launch   (prints "transport_round_trips_per_second X") -->
<launch>
  <arg name="steps" default="20000" doc="lockstep steps to time"/>
  <!-- As under sim.launch: every node receives /clock. -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="wallfollow_rl" type="bench_transport_probe" name="probe_sim" output="screen" required="true">
    <param name="role" value="sim"/>
    <param name="steps" value="$(arg steps)"/>
  </node>
  <node pkg="wallfollow_rl" type="bench_transport_probe" name="probe_controller" output="screen">
    <param name="role" value="controller"/>
  </node>
</launch>
