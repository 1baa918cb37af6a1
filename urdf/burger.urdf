<?xml version="1.0"?>
<!-- A TurtleBot3 Burger for RViz, written for this package from ROBOTIS's published dimensions
     (138 x 178 x 192 mm, wheel separation 0.160 m, wheel radius 0.033 m, the LDS-01 on top, 0.182 m
     above the ground and 32 mm behind the axle). Frames as on the robot: base_footprint on the
     ground under the axle, base_link 10 mm above it. base_scan is the simulator's (a static
     transform of the model chosen), so it is not a link here; the scanner is drawn where it sits. -->
<robot name="burger">
  <material name="dark"><color rgba="0.25 0.25 0.25 1"/></material>
  <material name="body"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="lidar"><color rgba="0.1 0.1 0.1 1"/></material>

  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.010" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <!-- the stacked plates: 138 mm long, centred 32 mm behind the axle, 0.142 m wide -->
    <visual>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <geometry><box size="0.138 0.142 0.140"/></geometry>
      <material name="body"/>
    </visual>
    <!-- the LDS-01 on top, centred 0.182 m above base_footprint -->
    <visual>
      <origin xyz="-0.032 0 0.162" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.040"/></geometry>
      <material name="lidar"/>
    </visual>
    <!-- the caster behind -->
    <visual>
      <origin xyz="-0.081 0 -0.004" rpy="0 0 0"/>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <link name="wheel_left_link">
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="wheel_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.080 0.023" rpy="0 0 0"/>
  </joint>

  <link name="wheel_right_link">
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="wheel_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.080 0.023" rpy="0 0 0"/>
  </joint>
</robot>
