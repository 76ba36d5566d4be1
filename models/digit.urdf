<?xml version="1.0"?>
<!--
  Digit (v3) for bipednav: the robot description the navigation side reads (urdfdom).
  Same robot, frames and sensor mounts as models/digit.xml (tests/model checks they agree).
  Frames: REP-103 (x forward, y left, z up). Sensor links: x = optical axis / forward.
  base_footprint: the ground projection of the base in the standing pose; its collision
  cylinder is the planar footprint the costmaps and planners use (radius in metres).
-->
<robot name="digit">
  <link name="base">
    <inertial><mass value="25"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.22 0.32 0.5"/></geometry></collision>
  </link>
  <link name="base_footprint">
    <collision><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><cylinder radius="0.3" length="0.01"/></geometry></collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base"/><child link="base_footprint"/>
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
  </joint>
  <link name="depth_front">
  </link>
  <joint name="depth_front_mount" type="fixed">
    <parent link="base"/><child link="depth_front"/>
    <origin xyz="0.062 0.025 -0.025" rpy="0 0.785398163 0"/>
  </joint>
  <link name="depth_rear">
  </link>
  <joint name="depth_rear_mount" type="fixed">
    <parent link="base"/><child link="depth_rear"/>
    <origin xyz="0 0.025 -0.025" rpy="0 0.785398163 3.141592654"/>
  </joint>
  <link name="lidar">
  </link>
  <joint name="lidar_mount" type="fixed">
    <parent link="base"/><child link="lidar"/>
    <origin xyz="0.025 0 0.475" rpy="0 0 0"/>
  </joint>
  <link name="left_hip_roll">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_hip_roll" type="revolute">
    <parent link="base"/><child link="left_hip_roll"/>
    <origin xyz="0 0.091 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.26" upper="0.26" effort="100" velocity="10"/>
  </joint>
  <link name="left_hip_yaw">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="left_hip_roll"/><child link="left_hip_yaw"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.33" upper="0.33" effort="100" velocity="10"/>
  </joint>
  <link name="left_hip_pitch">
    <inertial><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_yaw"/><child link="left_hip_pitch"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="10"/>
  </joint>
  <link name="left_knee">
    <inertial><mass value="0.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_knee" type="revolute">
    <parent link="left_hip_pitch"/><child link="left_knee"/>
    <origin xyz="0.089 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.0" effort="100" velocity="10"/>
  </joint>
  <link name="left_shin">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_shin" type="revolute">
    <parent link="left_knee"/><child link="left_shin"/>
    <origin xyz="0.02 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0.35" effort="100" velocity="10"/>
  </joint>
  <link name="left_tarsus">
    <inertial><mass value="0.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_tarsus" type="revolute">
    <parent link="left_shin"/><child link="left_tarsus"/>
    <origin xyz="-0.258 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.2" effort="100" velocity="10"/>
  </joint>
  <link name="left_toe_pitch">
    <inertial><mass value="0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_toe_pitch" type="revolute">
    <parent link="left_tarsus"/><child link="left_toe_pitch"/>
    <origin xyz="0.149 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="10"/>
  </joint>
  <link name="left_toe_roll">
    <inertial><mass value="0.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_toe_roll" type="revolute">
    <parent link="left_toe_pitch"/><child link="left_toe_roll"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="10"/>
  </joint>
  <link name="left_shoulder_roll">
    <inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="base"/><child link="left_shoulder_roll"/>
    <origin xyz="0 0.2 0.35" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.3" upper="1.3" effort="100" velocity="10"/>
  </joint>
  <link name="left_shoulder_pitch">
    <inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="left_shoulder_roll"/><child link="left_shoulder_pitch"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="10"/>
  </joint>
  <link name="left_shoulder_yaw">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_pitch"/><child link="left_shoulder_yaw"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7" upper="1.7" effort="100" velocity="10"/>
  </joint>
  <link name="left_elbow">
    <inertial><mass value="0.9"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="left_elbow" type="revolute">
    <parent link="left_shoulder_yaw"/><child link="left_elbow"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="100" velocity="10"/>
  </joint>
  <link name="right_hip_roll">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_hip_roll" type="revolute">
    <parent link="base"/><child link="right_hip_roll"/>
    <origin xyz="0 -0.091 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.26" upper="0.26" effort="100" velocity="10"/>
  </joint>
  <link name="right_hip_yaw">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="right_hip_roll"/><child link="right_hip_yaw"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.33" upper="0.33" effort="100" velocity="10"/>
  </joint>
  <link name="right_hip_pitch">
    <inertial><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_yaw"/><child link="right_hip_pitch"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="10"/>
  </joint>
  <link name="right_knee">
    <inertial><mass value="0.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_knee" type="revolute">
    <parent link="right_hip_pitch"/><child link="right_knee"/>
    <origin xyz="0.089 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.0" effort="100" velocity="10"/>
  </joint>
  <link name="right_shin">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_shin" type="revolute">
    <parent link="right_knee"/><child link="right_shin"/>
    <origin xyz="0.02 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0.35" effort="100" velocity="10"/>
  </joint>
  <link name="right_tarsus">
    <inertial><mass value="0.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_tarsus" type="revolute">
    <parent link="right_shin"/><child link="right_tarsus"/>
    <origin xyz="-0.258 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.2" effort="100" velocity="10"/>
  </joint>
  <link name="right_toe_pitch">
    <inertial><mass value="0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_toe_pitch" type="revolute">
    <parent link="right_tarsus"/><child link="right_toe_pitch"/>
    <origin xyz="0.149 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="10"/>
  </joint>
  <link name="right_toe_roll">
    <inertial><mass value="0.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_toe_roll" type="revolute">
    <parent link="right_toe_pitch"/><child link="right_toe_roll"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="10"/>
  </joint>
  <link name="right_shoulder_roll">
    <inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="base"/><child link="right_shoulder_roll"/>
    <origin xyz="0 -0.2 0.35" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.3" upper="1.3" effort="100" velocity="10"/>
  </joint>
  <link name="right_shoulder_pitch">
    <inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="right_shoulder_roll"/><child link="right_shoulder_pitch"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="10"/>
  </joint>
  <link name="right_shoulder_yaw">
    <inertial><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_pitch"/><child link="right_shoulder_yaw"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7" upper="1.7" effort="100" velocity="10"/>
  </joint>
  <link name="right_elbow">
    <inertial><mass value="0.9"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="right_elbow" type="revolute">
    <parent link="right_shoulder_yaw"/><child link="right_elbow"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="100" velocity="10"/>
  </joint>
</robot>
