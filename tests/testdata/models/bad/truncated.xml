<mujoco model="t">
  <worldbody>
    <body name="a">
      <geom size="0.1"/>
