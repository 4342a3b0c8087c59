<?xml version="1.0"?>
<!-- A parallel gripper on a swinging wrist, written for robodyn's tests: the right finger mimics
     the left one (multiplier 1), the right fingertip mimics the left one (multiplier 0.5,
     offset 0.1 rad). Gravity swings the wrist about x; the fingers slide along ±y. -->
<robot name="mimic_gripper">
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="palm">
    <inertial><origin xyz="0 0.01 -0.1" rpy="0.1 0 0"/><mass value="0.5"/>
      <inertia ixx="0.003" iyy="0.002" izz="0.0025" ixy="0.0001" ixz="0" iyz="0.0002"/></inertial>
  </link>
  <link name="left_finger">
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.1"/><inertia ixx="6e-5" iyy="6e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="right_finger">
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.12"/><inertia ixx="7e-5" iyy="7e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="left_tip">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.03"/><inertia ixx="5e-6" iyy="5e-6" izz="2e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="right_tip">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.04"/><inertia ixx="6e-6" iyy="6e-6" izz="2e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base"/><child link="palm"/><origin xyz="0 0 1"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/>
  </joint>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="palm"/><child link="left_finger"/><origin xyz="0 0.02 -0.15"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="palm"/><child link="right_finger"/><origin xyz="0 -0.02 -0.15"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="left_finger_joint"/>
  </joint>
  <joint name="left_tip_joint" type="revolute">
    <parent link="left_finger"/><child link="left_tip"/><origin xyz="0 0 -0.08"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="2"/>
  </joint>
  <joint name="right_tip_joint" type="revolute">
    <parent link="right_finger"/><child link="right_tip"/><origin xyz="0 0 -0.08"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="2"/>
    <mimic joint="left_tip_joint" multiplier="0.5" offset="0.1"/>
  </joint>
</robot>
