<mujoco model="bad">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="sphere" size="0.1"/>
      <body name="arm" pos="0 0 -0.2">
        <joint name="j" axis="0 0 0"/>
        <geom type="sphere" size="0.1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
