<?xml version="1.0"?>
<!-- A planar double pendulum for the scalar-type showcases (src/robodyn/scalars): two uniform
     rods of length 1 m swinging about y, angles measured from the downward vertical.
     Upper rod m1 = 1 kg, lower rod m2 = 2 kg; centres of mass at mid-length (lc = 0.5 m);
     inertia about the centre of mass m l² / 12 (thin rods, radius 2 cm about their axis). -->
<robot name="double_pendulum">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="1"/>
      <inertia ixx="0.083333333333333333" ixy="0" ixz="0" iyy="0.083333333333333333" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5"/>
      <geometry><cylinder length="1" radius="0.02"/></geometry>
    </visual>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="2"/>
      <inertia ixx="0.16666666666666667" ixy="0" ixz="0" iyy="0.16666666666666667" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5"/>
      <geometry><cylinder length="1" radius="0.02"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0 0 -1"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
