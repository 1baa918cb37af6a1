<!-- The transport limit of lockstep (bench/transport_probe.cpp): a scan, odom and ground_truth out per
     step, /clock at the simulator's lockstep_clock_rate, and a Twist back, between two nodes that do
     nothing else. Every default is what sim.launch and the simulator do; the other values measure
     what an earlier probe did (bench/README.md, Transport limit).
     roslaunch wallfollow_rl transport_probe.launch   (prints "transport_round_trips_per_second X") -->
<launch>
  <arg name="steps" default="20000" doc="lockstep steps to time"/>
  <arg name="use_sim_time" default="true" doc="as sim.launch: every node subscribes to /clock"/>
  <arg name="clock_rate" default="100.0" doc="Hz (wall) of /clock, as config/simulator.yaml's lockstep_clock_rate; 0 = every step"/>
  <arg name="shared" default="true" doc="publish scan, odom and ground_truth by shared pointer, as the simulator; false = by value"/>
  <arg name="latch" default="true" doc="latched publishers, as the simulator"/>
  <arg name="wait" default="0.001" doc="wall s a pass waits for cmd_vel when nothing is queued, as the simulator"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="wallfollow_rl" type="bench_transport_probe" name="probe_sim" output="screen" required="true">
    <param name="role" value="sim"/>
    <param name="steps" value="$(arg steps)"/>
    <param name="clock_rate" type="double" value="$(arg clock_rate)"/>
    <param name="shared" value="$(arg shared)"/>
    <param name="latch" value="$(arg latch)"/>
    <param name="wait" type="double" value="$(arg wait)"/>
  </node>
  <node pkg="wallfollow_rl" type="bench_transport_probe" name="probe_controller" output="screen">
    <param name="role" value="controller"/>
  </node>
</launch>
