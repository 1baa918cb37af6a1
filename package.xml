<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>wallfollow_rl</name>
  <version>0.1.0</version>
  <description>
    A TurtleBot3 Waffle Pi learns right-hand wall following by tabular reinforcement learning
    (Q-learning, SARSA, SARSA(lambda), Expected SARSA, Double Q-learning) in a fast, deterministic
    ODE-based simulator that speaks the same ROS topics as the real robot.
  </description>
  <!-- The authors of the repository's history (git log); the documentation ships in the package
       (README.md, docs/). No <url> until the repository has a public address: REP 149 makes it
       optional, and an invented one would send users nowhere. -->
  <maintainer email="maintainers@users.noreply.wallfollowrl.example">Wallfollowrl maintainers</maintainer>
  <author email="maintainers@users.noreply.wallfollowrl.example">Wallfollowrl maintainers</author>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>topic_tools</depend>
  <depend>tf2_msgs</depend>
  <depend>nodelet</depend>
  <!-- rosdep keys: ROS packages by name; system ones from rosdistro's rosdep/base.yaml (opende is
       Debian's libode-dev) and rosdep/python.yaml -->
  <depend>opende</depend>
  <depend>yaml-cpp</depend>

  <!-- What the robot runs (robot.launch: the learner in run mode, robot_state_publisher) -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <!-- Desktop only: RViz, the Python tools (plots, experiments, evaluation). A robot that only
       drives a table can skip them with rosdep's skip-keys option (docs/real_robot.md) -->
  <exec_depend>rviz</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- run_experiments.py with a hosts file: the master's host name, roslaunch's SSH to other machines -->
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>python3-paramiko</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <!-- fault_injection.py sets /use_sim_time with the rosparam command -->
  <test_depend>rosparam</test_depend>
  <!-- test_run_experiments_hosts: an sshd on a loopback port as a second machine -->
  <test_depend>openssh-server</test_depend>
  <test_depend>openssh-client</test_depend>

  <export>
    <wallfollow_rl plugin="${prefix}/strategies_plugins.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
