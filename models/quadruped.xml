<!-- quadruped: an ANYmal-class legged robot (Grove Studio, written for this project; not the
     ANYbotics model). About 37 kg: a 22 kg trunk and four 3-DoF legs (HAA about x, HFE about y,
     KFE about y), 12 PD position actuators. The defined pose (all joints 0) stands with
     bent knees: the bend is in the geometry. -->
<mujoco model="quadruped">
  <compiler angle="degree"/>
  <option timestep="0.005" gravity="0 0 -9.81"/>

  <default>
    <joint type="hinge" limited="true" armature="0.05" damping="1"/>
    <geom contype="1" conaffinity="1" friction="0.9 0.005 0.0001" solref="0.02 1" rgba="0.85 0.45 0.15 1"/>
    <default class="haa"><joint axis="1 0 0" range="-45 45"/></default>
    <default class="hfe"><joint axis="0 1 0" range="-90 90"/></default>
    <default class="kfe"><joint axis="0 1 0" range="-90 90"/></default>
    <default class="foot"><geom type="sphere" size="0.03" mass="0.1" friction="1.0 0.005 0.0001" rgba="0.2 0.2 0.2 1"/></default>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" rgba="0.35 0.40 0.45 1"/>
    <camera name="side" pos="0 -2.5 0.8" xyaxes="1 0 0 0 0.2 1"/>
    <body name="trunk" pos="0 0 0.53">
      <freejoint name="root"/>
      <camera name="track" mode="track" pos="0 -2.5 0.3" xyaxes="1 0 0 0 0.1 1"/>
      <geom name="trunk" type="box" size="0.28 0.12 0.08" mass="22"/>
      <!-- Each leg: hip (HAA) -> thigh (HFE) -> shank (KFE). Thigh 0.28 m, shank 0.30 m. -->
      <body name="LF_hip" pos="0.28 0.12 0">
        <joint name="LF_HAA" class="haa"/>
        <geom type="cylinder" fromto="0 0 0 0 0.06 0" size="0.05" mass="1.5"/>
        <body name="LF_thigh" pos="0 0.08 0">
          <joint name="LF_HFE" class="hfe"/>
          <geom type="capsule" fromto="0 0 0 -0.16 0 -0.23" size="0.035" mass="1.6"/>
          <body name="LF_shank" pos="-0.16 0 -0.23">
            <joint name="LF_KFE" class="kfe"/>
            <geom type="capsule" fromto="0 0 0 0.16 0 -0.25" size="0.025" mass="0.5"/>
            <geom name="LF_foot" class="foot" pos="0.16 0 -0.25"/>
          </body>
        </body>
      </body>
      <body name="RF_hip" pos="0.28 -0.12 0">
        <joint name="RF_HAA" class="haa"/>
        <geom type="cylinder" fromto="0 0 0 0 -0.06 0" size="0.05" mass="1.5"/>
        <body name="RF_thigh" pos="0 -0.08 0">
          <joint name="RF_HFE" class="hfe"/>
          <geom type="capsule" fromto="0 0 0 -0.16 0 -0.23" size="0.035" mass="1.6"/>
          <body name="RF_shank" pos="-0.16 0 -0.23">
            <joint name="RF_KFE" class="kfe"/>
            <geom type="capsule" fromto="0 0 0 0.16 0 -0.25" size="0.025" mass="0.5"/>
            <geom name="RF_foot" class="foot" pos="0.16 0 -0.25"/>
          </body>
        </body>
      </body>
      <body name="LH_hip" pos="-0.28 0.12 0">
        <joint name="LH_HAA" class="haa"/>
        <geom type="cylinder" fromto="0 0 0 0 0.06 0" size="0.05" mass="1.5"/>
        <body name="LH_thigh" pos="0 0.08 0">
          <joint name="LH_HFE" class="hfe"/>
          <geom type="capsule" fromto="0 0 0 0.16 0 -0.23" size="0.035" mass="1.6"/>
          <body name="LH_shank" pos="0.16 0 -0.23">
            <joint name="LH_KFE" class="kfe"/>
            <geom type="capsule" fromto="0 0 0 -0.16 0 -0.25" size="0.025" mass="0.5"/>
            <geom name="LH_foot" class="foot" pos="-0.16 0 -0.25"/>
          </body>
        </body>
      </body>
      <body name="RH_hip" pos="-0.28 -0.12 0">
        <joint name="RH_HAA" class="haa"/>
        <geom type="cylinder" fromto="0 0 0 0 -0.06 0" size="0.05" mass="1.5"/>
        <body name="RH_thigh" pos="0 -0.08 0">
          <joint name="RH_HFE" class="hfe"/>
          <geom type="capsule" fromto="0 0 0 0.16 0 -0.23" size="0.035" mass="1.6"/>
          <body name="RH_shank" pos="0.16 0 -0.23">
            <joint name="RH_KFE" class="kfe"/>
            <geom type="capsule" fromto="0 0 0 -0.16 0 -0.25" size="0.025" mass="0.5"/>
            <geom name="RH_foot" class="foot" pos="-0.16 0 -0.25"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="LF_HAA" joint="LF_HAA" kp="150" kv="2" forcerange="-80 80"/>
    <position name="LF_HFE" joint="LF_HFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="LF_KFE" joint="LF_KFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RF_HAA" joint="RF_HAA" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RF_HFE" joint="RF_HFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RF_KFE" joint="RF_KFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="LH_HAA" joint="LH_HAA" kp="150" kv="2" forcerange="-80 80"/>
    <position name="LH_HFE" joint="LH_HFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="LH_KFE" joint="LH_KFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RH_HAA" joint="RH_HAA" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RH_HFE" joint="RH_HFE" kp="150" kv="2" forcerange="-80 80"/>
    <position name="RH_KFE" joint="RH_KFE" kp="150" kv="2" forcerange="-80 80"/>
  </actuator>
</mujoco>
