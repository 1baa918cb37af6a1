<!-- Record a run into a bag (docs/rosbag.md). Relative topic names: include it inside the
     <group ns> of a run to record that run. train.launch and run.launch include it (record:=true);
     use it directly for any other run, e.g. next to evaluate.launch or a real robot:
     roslaunch wallfollow_rl record.launch name:=pd_paper out:=/tmp/bags
     profile:=full records everything RViz and the tools need; profile:=learning leaves out the scans,
     odometry and tf (an order of magnitude smaller: enough for learn_from_bag, the plots and the
     episode statistics, not for playback into RViz or evaluate). Long runs are split into parts of
     split_size MB (NAME_0.bag, NAME_1.bag, ...); max_splits > 0 keeps only the newest parts.
     Topics are stored as given (relative: `scan`, not `/scan`), so a bag plays back into any
     namespace. tcpnodelay: a lockstep run publishes a step every millisecond or so, and Nagle's
     batching let bursts overflow the recorder's 100-message queues (steps were lost). -->
<launch>
  <arg name="name" default="run" doc="bag name, says what run it is (e.g. train_q_learning_paper_seed1)"/>
  <arg name="out" default="." doc="directory of the bag (relative: from the current directory)"/>
  <arg name="stamp" default="false" doc="true: append the date and time to the name (rosbag -o)"/>
  <arg name="profile" default="full" doc="full | learning (see above)"/>
  <arg name="split_size" default="1024" doc="MB per bag part; 0: one file"/>
  <arg name="max_splits" default="0" doc="keep only the newest N parts; 0: keep all"/>
  <arg name="lz4" default="true" doc="LZ4 chunk compression (cheap; scans compress about 2x)"/>
  <arg name="extra_topics" default="" doc="more topics to record, space separated"/>

  <arg name="out_dir" value="$(eval arg('out') if str(arg('out')).startswith('/') else env('PWD') + '/' + str(arg('out')))"/>
  <arg name="learning_topics" value="transition episode collision ground_truth world_markers robot_markers"/>
  <arg name="full_topics" value="scan odom ground_truth cmd_vel /tf /tf_static collision episode transition world_markers robot_markers"/>
  <arg name="topics" value="$(eval (arg('full_topics') if arg('profile') == 'full' else arg('learning_topics')) + ' ' + arg('extra_topics'))"/>
  <arg name="name_flag" value="$(eval ('-o ' if arg('stamp') else '-O ') + arg('out_dir') + '/' + arg('name') + ('' if arg('stamp') else '.bag'))"/>
  <arg name="lz4_flag" value="$(eval '--lz4' if arg('lz4') else '')"/>
  <arg name="split_flags" value="$(eval ('--split --size=' + str(arg('split_size')) + ((' --max-splits=' + str(arg('max_splits'))) if int(arg('max_splits')) > 0 else '')) if int(arg('split_size')) > 0 else '')"/>

  <!-- The prefix makes the directory first: the learner may not have created it yet. -->
  <node pkg="rosbag" type="record" name="record" output="log"
        launch-prefix="bash -c 'mkdir -p &quot;$(arg out_dir)&quot; &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'"
        args="$(arg name_flag) $(arg split_flags) $(arg lz4_flag) --tcpnodelay $(arg topics)"/>
</launch>
