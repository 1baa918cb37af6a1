<library path="lib/libwallfollow_rl_nodelets">
  <class name="wallfollow_rl/Simulator" type="wallfollow_rl::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>The simulator node (SimulatorRos) on a thread of its own in a nodelet manager.</description>
  </class>
  <class name="wallfollow_rl/Learner" type="wallfollow_rl::LearnerNodelet" base_class_type="nodelet::Nodelet">
    <description>The learner node (LearnerRos: train, run, evaluate) on a thread of its own; sets ~exit_status and unloads itself when done.</description>
  </class>
  <class name="wallfollow_rl/PdFollower" type="wallfollow_rl::PdFollowerNodelet" base_class_type="nodelet::Nodelet">
    <description>The PD wall-follower baseline (PdFollowerRos) on a thread of its own.</description>
  </class>
</library>
