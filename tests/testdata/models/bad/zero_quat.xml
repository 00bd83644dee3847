<mujoco model="bad">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="b" quat="0 0 0 0">
      <freejoint/>
      <geom type="sphere" size="0.1"/>
    </body>
  </worldbody>
</mujoco>
