<!-- Evaluates one controller on one world (docs/evaluation.md): the simulator, the controller and the
     evaluator, which writes <out>/evaluation.yaml and <out>/trajectory.csv and then exits, ending
     the launch. Relative names only: include it in a <group ns> with <remap from="/clock" to="clock"/>
     to run several evaluations on one master (scripts/run_experiments.py does).
       roslaunch wallfollow_rl evaluate.launch world:=straight controller:=pd out:=/tmp/eval_straight
       roslaunch wallfollow_rl evaluate.launch world:=paper controller:=table q_table:=/path/q_table.yaml duration:=600 laps:=2 out:=/tmp/eval_paper -->
<launch>
  <arg name="world" default="paper" doc="a world name in worlds/ (paper, straight, inside_corner, outside_corner, i_turn, u_turn) or a path"/>
  <arg name="controller" default="pd" doc="pd: the PD baseline; table: the learner in run mode on q_table"/>
  <arg name="q_table" default="none" doc="Q-table YAML (controller:=table needs one)"/>
  <arg name="start" default="task" doc="start pose name (task: the world's task start, else its first start)"/>
  <arg name="lockstep" default="true" doc="true: the simulator waits for every command (deterministic, as fast as the CPU allows); false: real time"/>
  <arg name="duration" default="0" doc="s of simulated time; 0 = none (a behaviour world stops at its goal or time limit)"/>
  <arg name="laps" default="0" doc="stop after this many laps (worlds with a lap); 0 = none"/>
  <arg name="stop_on_collision" default="true" doc="true: the evaluation ends at the first collision"/>
  <arg name="out" doc="output directory of evaluation.yaml and trajectory.csv (required: every evaluation writes its results, and one folder holds one evaluation)"/>
  <arg name="seed" default="1" doc="simulator seed (scan noise)"/>
  <arg name="noise" default="true" doc="LDS-01 range noise"/>
  <arg name="scan_rate" default="10.0" doc="Hz: scans and decisions per second (the real LDS-01 spins at 5 Hz; docs/real_robot.md)"/>
  <arg name="latency" default="0.0" doc="s (0..1): scan-to-command latency (docs/real_robot.md)"/>
  <arg name="accel_limits" default="false" doc="true: the Waffle Pi's acceleration limits"/>
  <arg name="dropout" default="0.0" doc="share of beams (0..1) that read no return"/>
  <arg name="rviz" default="false" doc="true: RViz with config/wallfollow.rviz"/>
  <arg name="exit_when_done" default="true" doc="false keeps the evaluator (and the launch) up after it wrote its results"/>
  <arg name="record" default="false" doc="true: record the evaluation into out/ (see record.launch, docs/rosbag.md)"/>
  <arg name="record_profile" default="full" doc="full | learning"/>
  <arg name="split_size" default="1024" doc="MB per bag part (0: one file)"/>

  <!-- Relative out paths start at the directory roslaunch was started in (not ~/.ros); computed where
       used, not in an <arg>, so that roslaunch can list the arguments (its ros-args option leaves out unset). -->

  <include file="$(find wallfollow_rl)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="start" value="$(eval 'first' if arg('start') in ('', 'task') else arg('start'))"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="scan_rate" value="$(arg scan_rate)"/>
    <arg name="latency" value="$(arg latency)"/>
    <arg name="accel_limits" value="$(arg accel_limits)"/>
    <arg name="dropout" value="$(arg dropout)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="record" value="$(arg record)"/>
  </include>

  <!-- Declared first so that it usually pauses the simulator before a controller drives it. -->
  <node pkg="wallfollow_rl" type="evaluator" name="evaluator" clear_params="true" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="worlds_dir" value="$(find wallfollow_rl)/worlds"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <param name="start" value="$(eval '' if arg('start') in ('', 'task') else arg('start'))"/>
    <param name="reset" value="true"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="laps" value="$(arg laps)"/>
    <param name="stop_on_collision" value="$(arg stop_on_collision)"/>
    <param name="out" value="$(eval arg('out') if str(arg('out')).startswith('/') else env('PWD') + '/' + str(arg('out')))"/>
    <!-- A scan gap is judged against the scan period. -->
    <param name="scan_period" value="$(eval 1.0 / float(arg('scan_rate')))"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="q_table" value="$(eval '' if arg('q_table') in ('', 'none') else arg('q_table'))"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>
  <node if="$(eval controller == 'pd')" pkg="wallfollow_rl" type="pd_follower" name="pd_follower" clear_params="true" output="log">
    <rosparam command="load" file="$(find wallfollow_rl)/config/pd_follower.yaml"/>
  </node>

  <node if="$(eval controller == 'table')" pkg="wallfollow_rl" type="learner" name="learner" clear_params="true" output="log">
    <param name="mode" value="run"/>
    <!-- Lockstep: a scan sent twice (one stamp) is answered once; in real time every scan is. -->
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="q_table" value="$(eval '' if arg('q_table') in ('', 'none') else arg('q_table'))"/>
    <param name="launch_dir" value="$(optenv PWD)"/>
    <!-- Recording: no command before the recorder listens; the counts of what it published go to the recorder. -->
    <param name="wait_for_recorder" value="$(arg record)"/>
  </node>

  <!-- The bag says what run it is: out/eval_CONTROLLER_WORLD_0.bag (split parts _1, _2...). -->
  <include if="$(arg record)" file="$(find wallfollow_rl)/launch/record.launch">
    <arg name="name" value="$(eval 'eval_' + str(arg('controller')) + '_' + str(arg('world')).split('/')[-1].replace('.yaml', ''))"/>
    <arg name="out" value="$(eval arg('out') if str(arg('out')).startswith('/') else env('PWD') + '/' + str(arg('out')))"/>
    <arg name="profile" value="$(arg record_profile)"/>
    <arg name="split_size" value="$(arg split_size)"/>
  </include>

</launch>
