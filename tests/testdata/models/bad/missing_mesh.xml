<mujoco model="bad">
  <asset>
    <mesh name="m" file="meshes/does_not_exist.stl"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="mesh" mesh="m"/>
    </body>
  </worldbody>
</mujoco>
