<?xml version="1.0"?>
<!-- Objects resting on the ground: a scene whose root link is the world, each object on its own
     floating joint, touching the ground (or the crate under the lid) at zero penetration.
     `robodyn simulate objects_on_ground.urdf --ground --json` lets them settle. Written for
     robodyn (same licence as the project). -->
<robot name="objects_on_ground">
  <link name="world"/>
  <link name="box">
    <inertial><mass value="1.0"/><inertia ixx="0.0083" iyy="0.0042" izz="0.0108" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.2 0.3 0.1"/></geometry></visual>
    <collision><geometry><box size="0.2 0.3 0.1"/></geometry></collision>
  </link>
  <joint name="box_joint" type="floating">
    <parent link="world"/><child link="box"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="ball">
    <inertial><mass value="2.0"/><inertia ixx="0.008" iyy="0.008" izz="0.008" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><sphere radius="0.1"/></geometry></visual>
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <joint name="ball_joint" type="floating">
    <parent link="world"/><child link="ball"/>
    <origin xyz="1 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="capsule">
    <inertial><mass value="1.5"/><inertia ixx="0.02" iyy="0.02" izz="0.0019" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><capsule radius="0.05" length="0.3"/></geometry></visual>
    <collision><geometry><capsule radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <joint name="capsule_joint" type="floating">
    <parent link="world"/><child link="capsule"/>
    <origin xyz="2 0 0.05" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="can">
    <inertial><mass value="3.0"/><inertia ixx="0.015" iyy="0.015" izz="0.0096" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><cylinder radius="0.08" length="0.2"/></geometry></visual>
    <collision><geometry><cylinder radius="0.08" length="0.2"/></geometry></collision>
  </link>
  <joint name="can_joint" type="floating">
    <parent link="world"/><child link="can"/>
    <origin xyz="3 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="crate">
    <inertial><mass value="2.0"/><inertia ixx="0.0167" iyy="0.0167" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.3 0.3 0.1"/></geometry></visual>
    <collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision>
  </link>
  <joint name="crate_joint" type="floating">
    <parent link="world"/><child link="crate"/>
    <origin xyz="0 1 0.05" rpy="0 0 0"/>
  </joint>
  <link name="lid">
    <inertial><mass value="1.0"/><inertia ixx="0.0039" iyy="0.0039" izz="0.0067" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.2 0.2 0.08"/></geometry></visual>
    <collision><geometry><box size="0.2 0.2 0.08"/></geometry></collision>
  </link>
  <joint name="lid_joint" type="floating">
    <parent link="world"/><child link="lid"/>
    <origin xyz="0 1 0.14" rpy="0 0 0"/>
  </joint>
</robot>
