<!-- A double pendulum on a base welded to the world, written for robodyn's tests: explicit
     <inertial> elements (a full inertia matrix with products of inertia, and principal
     moments in a rotated principal frame), joint anchors, a reference angle and a site. -->
<mujoco model="pendulum_inertial">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 2">
      <geom name="base_cylinder" type="cylinder" size="0.05 0.05" mass="3"/>
      <body name="link1" pos="0.1 0 0" quat="0.9659258 0 0.258819 0">
        <joint name="j1" axis="0 1 0" pos="0 0 0.05" damping="0.2"/>
        <inertial pos="0.02 0.01 -0.3" mass="1.3" fullinertia="0.05 0.045 0.012 0.002 -0.003 0.001"/>
        <body name="link2" pos="0 0 -0.6">
          <joint name="j2" axis="1 0 0" pos="0.01 0.02 0" ref="0.3"/>
          <inertial pos="0 0 -0.25" quat="0.9 0.1 0.3 0.2" mass="0.7" diaginertia="0.03 0.025 0.008"/>
          <site name="tip" pos="0 0 -0.5"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
