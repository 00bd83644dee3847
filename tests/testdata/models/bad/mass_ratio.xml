<mujoco model="bad">
  <worldbody>
    <body name="heavy" pos="0 0 1">
      <freejoint/>
      <geom type="sphere" size="0.1" mass="1e5"/>
      <body name="light" pos="0 0 0.3">
        <joint name="hinge" axis="0 1 0"/>
        <geom type="sphere" size="0.1" mass="1e-5"/>
      </body>
    </body>
  </worldbody>
</mujoco>
