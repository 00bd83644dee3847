<mujoco model="bad">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="sphere" size="0.1"/>
      <body name="b"><joint name="sh" type="ball"/><geom type="sphere" size="0.1"/></body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m" joint="sh"/>
  </actuator>
</mujoco>
