<mujoco model="bad">
  <worldbody>
    <body name="torso" pos="0 0 1">
      <joint name="hinge" axis="0 1 0"/>
      <geom type="sphere" size="0.1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="p" joint="hinge" kp="1e300"/>
  </actuator>
</mujoco>
