<!-- Play a recorded bag back on simulated time (docs/rosbag.md).
     In RViz (walls, robot, scan, trail):   roslaunch wallfollow_rl play.launch bag:=out/train_q_learning_paper_seed1_0.bag
     Evaluate a table on the recorded scans (greedy action vs recorded action, agreement, state visits):
       roslaunch wallfollow_rl play.launch bag:=run_hand_table_paper_2026-12-12-14-00-00_0.bag evaluate:=true \
                 q_table:=config/hand_table.yaml out:=/tmp/bag_eval rviz:=false rate:=20
     The evaluating learner writes out/bag_evaluation.yaml and out/bag_steps.csv and the launch ends. -->
<launch>
  <arg name="bag" doc="the bag file(s), space separated (the parts of a split recording: in order); required: there is nothing to play without one"/>
  <arg name="rviz" default="true" doc="true: RViz with config/wallfollow.rviz"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL waffle_pi)" doc="the TurtleBot3 recorded, for its model in RViz: burger | waffle_pi (default $TURTLEBOT3_MODEL, else waffle_pi)"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="start" default="0" doc="s into the bag"/>
  <arg name="loop" default="false" doc="true: play the bag again and again"/>
  <arg name="evaluate" default="false" doc="true: the learner in evaluate mode on the recorded scans"/>
  <arg name="q_table" default="none" doc="evaluate: the table to evaluate (evaluate:=true needs one)"/>
  <arg name="out" default="none" doc="evaluate: directory of the report (none: the log only)"/>
  <arg name="preset" default="default" doc="evaluate: default | paper or a preset YAML (the table's own state discretiser wins)"/>

  <arg name="preset_file" value="$(eval arg('preset') if ('/' in str(arg('preset')) or str(arg('preset')).endswith('.yaml')) else find('wallfollow_rl') + '/config/' + str(arg('preset')) + '.yaml')"/>

  <arg name="play_required" value="$(eval not arg('evaluate'))"/>

  <!-- rosbag play's arguments are computed in its args attribute (one eval), not in <arg>s that
       roslaunch would list as arguments to set. -->
  <param name="/use_sim_time" value="true"/>

  <!-- Evaluate: the recorded commands and steps move to recorded/, where the learner compares
       them with its own; the player waits for the learner so that it misses no scan. -->
  <node pkg="rosbag" type="play" name="play" clear_params="true" output="screen" required="$(arg play_required)"
        args="$(eval '--clock -r %s -s %s' % (arg('rate'), arg('start')) + (' -l' if arg('loop') else '') + (' --wait-for-subscribers --queue=1000 --topics scan collision cmd_vel transition /scan /collision /cmd_vel /transition' if arg('evaluate') else '') + ' --bags ' + str(arg('bag')))"
        launch-prefix="bash -c 'cd &quot;$(optenv PWD .)&quot; &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'">
    <!-- The prefix: relative bag paths start in the user's directory. -->
    <remap if="$(arg evaluate)" from="/cmd_vel" to="recorded/cmd_vel"/>
    <remap if="$(arg evaluate)" from="/transition" to="recorded/transition"/>
  </node>

  <node if="$(arg evaluate)" pkg="wallfollow_rl" type="learner" name="bag_evaluator" clear_params="true" output="screen" required="true">
    <param name="preset" value="$(arg preset_file)"/>
    <param name="mode" value="evaluate"/>
    <param name="use_reset" value="false"/>
    <param name="compare_recorded" value="true"/>
    <param name="episodes" value="1000000000"/>
    <param name="q_table" value="$(eval '' if arg('q_table') in ('', 'none') else arg('q_table'))"/>
    <param name="out" value="$(eval '' if arg('out') in ('', 'none') else arg('out'))"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <!-- The bag as played: checked at start-up and its scans counted, so that a player that dies
         (an empty, truncated or damaged bag) is an error, not a wait or a half report. -->
    <param name="bag" value="$(arg bag)"/>
    <param name="bag_start" value="$(arg start)"/>
    <!-- The evaluator's own commands and steps must not mix with the bag's. -->
    <remap from="cmd_vel" to="evaluated/cmd_vel"/>
    <remap from="transition" to="evaluated/transition"/>
    <remap from="episode" to="evaluated/episode"/>
  </node>

  <include if="$(arg rviz)" file="$(find wallfollow_rl)/launch/description.launch">
    <arg name="model" value="$(arg model)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find wallfollow_rl)/config/wallfollow.rviz"/>
</launch>
