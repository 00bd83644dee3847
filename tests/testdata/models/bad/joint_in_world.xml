<mujoco model="bad">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <joint name="wj"/>
  </worldbody>
</mujoco>
