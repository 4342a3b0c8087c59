<!-- A free-floating tree with every MuJoCo joint type, written for robodyn's tests: a free
     joint, a ball, hinges with anchors and a reference angle, a body with two hinges, a slide,
     a welded body (merged, kept as a frame), sites (kept as frames) and primitive geoms whose
     inertias MuJoCo computes. Angles in degrees (MJCF's default). -->
<mujoco model="free_tree">
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0 0 1.2" quat="0.9238795 0 0.3826834 0">
      <freejoint name="root"/>
      <geom name="torso_box" type="box" size="0.15 0.1 0.25" density="800"/>
      <site name="imu" pos="0.02 0 0.1" quat="0.7071068 0 0 0.7071068"/>
      <body name="head" pos="0 0 0.35">
        <geom name="head_sphere" type="sphere" size="0.1" density="500"/>
      </body>
      <body name="upper_arm" pos="0 0.15 0.2">
        <joint name="shoulder" type="ball" pos="0 0 0.02" damping="0.1"/>
        <geom type="capsule" fromto="0 0 0 0 0.3 0" size="0.04"/>
        <body name="forearm" pos="0 0.3 0">
          <joint name="elbow" type="hinge" axis="0 0 1" pos="0 0.01 0" limited="true" range="-90 90" ref="10"/>
          <geom name="forearm_cylinder" type="cylinder" fromto="0 0 0 0.25 0 0" size="0.03"/>
          <site name="hand_tcp" pos="0.25 0 0"/>
        </body>
      </body>
      <body name="thigh" pos="0 -0.08 -0.3" euler="10 0 0">
        <joint name="hip_x" type="hinge" axis="1 0 0" pos="0 0 0.05"/>
        <joint name="hip_y" type="hinge" axis="0 1 0" pos="0.01 0 0.04"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.05"/>
        <body name="shin" pos="0 0 -0.4">
          <joint name="knee_slide" type="slide" axis="0 0.6 0.8" limited="true" range="-0.1 0.1"/>
          <geom name="shin_box" type="box" size="0.04 0.04 0.2" pos="0 0 -0.2" euler="0 15 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
