<?xml version="1.0"?>
<!-- 27 boxes (10 cm, 1 kg) in three layers of 3 × 3, each on its own floating joint from the
     world, dropped 5 mm onto the ground and onto each other (the upper layers offset a little):
     the scene of the contact benchmark still to be written (docs/contact.md). Written for robodyn
     (same licence as the project). -->
<robot name="box_pile">
  <link name="world"/>
  <link name="box0">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box0_joint" type="floating"><parent link="world"/><child link="box0"/><origin xyz="-0.120 -0.120 0.100"/></joint>
  <link name="box1">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box1_joint" type="floating"><parent link="world"/><child link="box1"/><origin xyz="0.000 -0.120 0.100"/></joint>
  <link name="box2">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box2_joint" type="floating"><parent link="world"/><child link="box2"/><origin xyz="0.120 -0.120 0.100"/></joint>
  <link name="box3">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box3_joint" type="floating"><parent link="world"/><child link="box3"/><origin xyz="-0.120 0.000 0.100"/></joint>
  <link name="box4">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box4_joint" type="floating"><parent link="world"/><child link="box4"/><origin xyz="0.000 0.000 0.100"/></joint>
  <link name="box5">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box5_joint" type="floating"><parent link="world"/><child link="box5"/><origin xyz="0.120 0.000 0.100"/></joint>
  <link name="box6">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box6_joint" type="floating"><parent link="world"/><child link="box6"/><origin xyz="-0.120 0.120 0.100"/></joint>
  <link name="box7">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box7_joint" type="floating"><parent link="world"/><child link="box7"/><origin xyz="0.000 0.120 0.100"/></joint>
  <link name="box8">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box8_joint" type="floating"><parent link="world"/><child link="box8"/><origin xyz="0.120 0.120 0.100"/></joint>
  <link name="box9">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box9_joint" type="floating"><parent link="world"/><child link="box9"/><origin xyz="-0.110 -0.125 0.210"/></joint>
  <link name="box10">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box10_joint" type="floating"><parent link="world"/><child link="box10"/><origin xyz="0.010 -0.125 0.210"/></joint>
  <link name="box11">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box11_joint" type="floating"><parent link="world"/><child link="box11"/><origin xyz="0.130 -0.125 0.210"/></joint>
  <link name="box12">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box12_joint" type="floating"><parent link="world"/><child link="box12"/><origin xyz="-0.110 -0.005 0.210"/></joint>
  <link name="box13">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box13_joint" type="floating"><parent link="world"/><child link="box13"/><origin xyz="0.010 -0.005 0.210"/></joint>
  <link name="box14">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box14_joint" type="floating"><parent link="world"/><child link="box14"/><origin xyz="0.130 -0.005 0.210"/></joint>
  <link name="box15">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box15_joint" type="floating"><parent link="world"/><child link="box15"/><origin xyz="-0.110 0.115 0.210"/></joint>
  <link name="box16">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box16_joint" type="floating"><parent link="world"/><child link="box16"/><origin xyz="0.010 0.115 0.210"/></joint>
  <link name="box17">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box17_joint" type="floating"><parent link="world"/><child link="box17"/><origin xyz="0.130 0.115 0.210"/></joint>
  <link name="box18">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box18_joint" type="floating"><parent link="world"/><child link="box18"/><origin xyz="-0.100 -0.130 0.320"/></joint>
  <link name="box19">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box19_joint" type="floating"><parent link="world"/><child link="box19"/><origin xyz="0.020 -0.130 0.320"/></joint>
  <link name="box20">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box20_joint" type="floating"><parent link="world"/><child link="box20"/><origin xyz="0.140 -0.130 0.320"/></joint>
  <link name="box21">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box21_joint" type="floating"><parent link="world"/><child link="box21"/><origin xyz="-0.100 -0.010 0.320"/></joint>
  <link name="box22">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box22_joint" type="floating"><parent link="world"/><child link="box22"/><origin xyz="0.020 -0.010 0.320"/></joint>
  <link name="box23">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box23_joint" type="floating"><parent link="world"/><child link="box23"/><origin xyz="0.140 -0.010 0.320"/></joint>
  <link name="box24">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box24_joint" type="floating"><parent link="world"/><child link="box24"/><origin xyz="-0.100 0.110 0.320"/></joint>
  <link name="box25">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box25_joint" type="floating"><parent link="world"/><child link="box25"/><origin xyz="0.020 0.110 0.320"/></joint>
  <link name="box26">
    <inertial><mass value="1"/><inertia ixx="0.00167" iyy="0.00167" izz="0.00167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="box26_joint" type="floating"><parent link="world"/><child link="box26"/><origin xyz="0.140 0.110 0.320"/></joint>
</robot>
