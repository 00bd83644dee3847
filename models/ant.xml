<!-- ant: a four-legged test robot (Grove Studio, written for this project).
     Free torso (sphere), 4 legs at 45 degrees, each with a hip (yaw, about z) and an ankle
     (about the leg's horizontal normal; lower legs point down at the defined pose): 8 hinges, 8 torque motors (ctrl in [-1, 1], gear 40).
     x is forward; the ant_forward task rewards velocity along +x (seed 000 C.2). -->
<mujoco model="ant">
  <compiler angle="degree"/>
  <option timestep="0.01" gravity="0 0 -9.81"/>

  <default>
    <joint type="hinge" limited="true" armature="0.2" damping="1"/>
    <geom type="capsule" contype="1" conaffinity="1" density="100" friction="1 0.005 0.0001" solref="0.02 1" rgba="0.80 0.60 0.40 1"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" rgba="0.35 0.40 0.45 1"/>
    <camera name="side" pos="0 -4 1.5" xyaxes="1 0 0 0 0.35 1"/>
    <body name="torso" pos="0 0 0.5">
      <freejoint name="root"/>
      <camera name="track" mode="track" pos="0 -4 1" xyaxes="1 0 0 0 0.25 1"/>
      <geom name="torso" type="sphere" size="0.25"/>
      <body name="front_left_leg" pos="0.2 0.2 0">
        <joint name="hip_1" axis="0 0 1" range="-30 30"/>
        <geom name="front_left_upper" fromto="0 0 0 0.2 0.2 0" size="0.08"/>
        <body name="front_left_foot" pos="0.2 0.2 0">
          <joint name="ankle_1" axis="-1 1 0" range="-40 40"/>
          <geom name="front_left_lower" fromto="0 0 0 0.2 0.2 -0.4" size="0.08"/>
        </body>
      </body>
      <body name="front_right_leg" pos="0.2 -0.2 0">
        <joint name="hip_2" axis="0 0 1" range="-30 30"/>
        <geom name="front_right_upper" fromto="0 0 0 0.2 -0.2 0" size="0.08"/>
        <body name="front_right_foot" pos="0.2 -0.2 0">
          <joint name="ankle_2" axis="1 1 0" range="-40 40"/>
          <geom name="front_right_lower" fromto="0 0 0 0.2 -0.2 -0.4" size="0.08"/>
        </body>
      </body>
      <body name="back_left_leg" pos="-0.2 0.2 0">
        <joint name="hip_3" axis="0 0 1" range="-30 30"/>
        <geom name="back_left_upper" fromto="0 0 0 -0.2 0.2 0" size="0.08"/>
        <body name="back_left_foot" pos="-0.2 0.2 0">
          <joint name="ankle_3" axis="-1 -1 0" range="-40 40"/>
          <geom name="back_left_lower" fromto="0 0 0 -0.2 0.2 -0.4" size="0.08"/>
        </body>
      </body>
      <body name="back_right_leg" pos="-0.2 -0.2 0">
        <joint name="hip_4" axis="0 0 1" range="-30 30"/>
        <geom name="back_right_upper" fromto="0 0 0 -0.2 -0.2 0" size="0.08"/>
        <body name="back_right_foot" pos="-0.2 -0.2 0">
          <joint name="ankle_4" axis="1 -1 0" range="-40 40"/>
          <geom name="back_right_lower" fromto="0 0 0 -0.2 -0.2 -0.4" size="0.08"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="hip_1" joint="hip_1" gear="40" ctrlrange="-1 1"/>
    <motor name="ankle_1" joint="ankle_1" gear="40" ctrlrange="-1 1"/>
    <motor name="hip_2" joint="hip_2" gear="40" ctrlrange="-1 1"/>
    <motor name="ankle_2" joint="ankle_2" gear="40" ctrlrange="-1 1"/>
    <motor name="hip_3" joint="hip_3" gear="40" ctrlrange="-1 1"/>
    <motor name="ankle_3" joint="ankle_3" gear="40" ctrlrange="-1 1"/>
    <motor name="hip_4" joint="hip_4" gear="40" ctrlrange="-1 1"/>
    <motor name="ankle_4" joint="ankle_4" gear="40" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
