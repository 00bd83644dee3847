<mujoco model="bad">
  <worldbody>
    <body name="torso" pos="0 0 2e4">
      <freejoint/>
      <geom type="sphere" size="0.1"/>
    </body>
  </worldbody>
</mujoco>
