<!-- A cart-pole written for robodyn's tests: a slide with a limit and damping, a hinge, and
     geom masses given directly. -->
<mujoco model="cartpole">
  <compiler angle="radian"/>
  <worldbody>
    <geom name="rail" type="box" size="2 0.02 0.02" contype="0" conaffinity="0"/>
    <body name="cart" pos="0 0 0.5">
      <joint name="slider" type="slide" axis="1 0 0" limited="true" range="-2 2" damping="0.5"/>
      <geom name="cart_box" type="box" size="0.2 0.1 0.05" mass="1"/>
      <body name="pole">
        <joint name="hinge" type="hinge" axis="0 1 0"/>
        <geom name="pole_capsule" type="capsule" fromto="0 0 0 0 0 0.6" size="0.02" mass="0.2"/>
      </body>
    </body>
  </worldbody>
</mujoco>
