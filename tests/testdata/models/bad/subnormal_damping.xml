<!-- cartpole: a cart on a rail (slide joint along x) with a hinged pole (about y)
     (Grove Studio, written for this project). One motor on the cart (ctrl in [-1, 1], gear 20 N).
     The pole starts upright (hinge = 0); the cart and pole do not collide with anything. -->
<mujoco model="cartpole">
  <compiler angle="degree"/>
  <option timestep="0.01" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.80 0.60 0.40 1"/>
    <joint damping="4.9e-324" armature="0"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 -0.1" contype="0" conaffinity="0" rgba="0.35 0.40 0.45 1"/>
    <geom name="rail" type="capsule" fromto="-3 0 1 3 0 1" size="0.02" rgba="0.3 0.3 0.3 1"/>
    <camera name="front" pos="0 -5 1.5" xyaxes="1 0 0 0 0.1 1"/>
    <body name="cart" pos="0 0 1">
      <joint name="slider" type="slide" axis="1 0 0" limited="true" range="-2.4 2.4"/>
      <geom name="cart" type="box" size="0.2 0.1 0.05" mass="1"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" limited="false"/>
        <geom name="pole" type="capsule" fromto="0 0 0 0 0 1" size="0.03" mass="0.1"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="slide" joint="slider" gear="20" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
