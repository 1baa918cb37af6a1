<!-- Record a run into a bag (docs/rosbag.md). Relative topic names: include it inside the
     <group ns> of a run to record that run. train.launch, run.launch and evaluate.launch include it
     (record:=true); use it directly for any other run, e.g. next to a real robot:
     roslaunch wallfollow_rl record.launch name:=pd_paper out:=/tmp/bags
     profile:=full records everything RViz and the tools need; profile:=learning leaves out the scans,
     odometry and tf (an order of magnitude smaller: enough for learn_from_bag, the plots and the
     episode statistics, not for playback into RViz or evaluate). Long runs are split into parts of
     split_size MB (NAME_0.bag, NAME_1.bag, ...); max_splits > 0 keeps only the newest parts.
     Topics are stored as given (relative: `scan`, not `/scan`), so a bag plays back into any
     namespace. The recorder is the package's bag_recorder, not `rosbag record`: its queues are
     unbounded, and at the end it checks the bag against the message counts the simulator and the
     learner report (launched with record:=true), printing one line: "bag complete: ..." or
     "bag INCOMPLETE: ..." (exit status 1). -->
<launch>
  <arg name="name" default="run" doc="bag name, says what run it is (e.g. train_q_learning_paper_seed1)"/>
  <arg name="out" default="." doc="directory of the bag (relative: from the current directory)"/>
  <arg name="stamp" default="false" doc="true: append the date and time to the name (like rosbag -o)"/>
  <arg name="profile" default="full" doc="full | learning (see above)"/>
  <arg name="split_size" default="1024" doc="MB per bag part; 0: one file"/>
  <arg name="max_splits" default="0" doc="keep only the newest N parts; 0: keep all"/>
  <arg name="lz4" default="true" doc="LZ4 chunk compression (cheap; scans compress about 2x)"/>
  <arg name="extra_topics" default="none" doc="more topics to record, space separated (none: no more)"/>
  <arg name="finish_timeout" default="10" doc="wall s the recorder waits at the end for the producers' last messages"/>

  <arg name="out_dir" value="$(eval arg('out') if str(arg('out')).startswith('/') else env('PWD') + '/' + str(arg('out')))"/>
  <arg name="learning_topics" value="transition episode collision ground_truth world_markers robot_markers"/>
  <arg name="full_topics" value="scan odom ground_truth cmd_vel /tf /tf_static collision episode transition world_markers robot_markers"/>
  <arg name="topics" value="$(eval (arg('full_topics') if arg('profile') == 'full' else arg('learning_topics')) + ' ' + ('' if arg('extra_topics') in ('', 'none') else str(arg('extra_topics'))))"/>

  <!-- The prefix makes the directory first: the learner may not have created it yet. -->
  <node pkg="wallfollow_rl" type="bag_recorder" name="record" clear_params="true" output="screen"
        launch-prefix="bash -c 'mkdir -p &quot;$(arg out_dir)&quot; &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'">
    <param name="topics" value="$(arg topics)"/>
    <param name="name" value="$(arg out_dir)/$(arg name)"/>
    <param name="stamp" value="$(arg stamp)"/>
    <param name="split_size" value="$(arg split_size)"/>
    <param name="max_splits" value="$(arg max_splits)"/>
    <param name="lz4" value="$(arg lz4)"/>
    <param name="finish_timeout" value="$(arg finish_timeout)"/>
  </node>
</launch>
