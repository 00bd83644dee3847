<mujoco model="bad">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="capsule" fromto="0 0 0 0 0 0" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
