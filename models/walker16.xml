<!-- walker16: the 16-joint humanoid of seed 001 (Grove Studio, written for this project).

     The seed's 16 logical joints, one hinge each, named as the seed names them, so an image-derived
     pose vector (grove pose) maps onto it one to one (sign +1):
       knee, hip_pitch, ankle, shoulder_pitch, elbow, wrist_pitch, hip_roll, shoulder_roll per side.
     Sign conventions are anatomical (the convention of engine/pose/joint_angles.h):
       hip_pitch / shoulder_pitch > 0 swings the limb forward; knee, elbow > 0 flex;
       ankle > 0 lifts the toes (dorsiflexion); wrist_pitch > 0 flexes the hand forward;
       hip_roll / shoulder_roll > 0 moves the limb away from the midline (abduction).
     Bodies, sizes and masses are humanoid15's (15 bodies in the same order, about 1.72 m, 68 kg), so
     the studio mannequin draws it; the trunk and head are rigid (no abdomen or neck joints) and the
     hands hang from a wrist hinge. z up, x forward, y to the character's left; free root on the
     pelvis. Feet are boxes named right_foot / left_foot (contact reports). Primitive collision
     shapes only (capsules, spheres, boxes).
-->
<mujoco model="walker16">
  <compiler angle="degree" eulerseq="xyz"/>
  <option timestep="0.0083333333333333" gravity="0 0 -9.81"/>

  <default>
    <geom contype="1" conaffinity="1" friction="0.9 0.005 0.0001" solref="0.02 1" rgba="0.80 0.62 0.48 1"/>
    <joint type="hinge" limited="true" armature="0.02" damping="2" stiffness="0"/>
    <default class="spine">
      <joint armature="0.05" damping="20"/>
    </default>
    <default class="neck">
      <joint armature="0.02" damping="2"/>
    </default>
    <default class="shoulder">
      <joint armature="0.03" damping="2"/>
    </default>
    <default class="elbow">
      <joint armature="0.02" damping="1"/>
    </default>
    <default class="hip">
      <joint armature="0.05" damping="10"/>
    </default>
    <default class="knee">
      <joint armature="0.03" damping="8"/>
    </default>
    <!-- Arms collide with the floor and each other, not with the trunk or legs (hanging arms
         touch the hips at the defined pose). -->
    <default class="arm">
      <geom contype="2" conaffinity="2"/>
    </default>
    <default class="wrist">
      <joint armature="0.01" damping="0.5"/>
    </default>
    <default class="ankle">
      <joint armature="0.04" damping="3"/>
      <geom friction="1.0 0.005 0.0001" rgba="0.30 0.30 0.34 1"/>
    </default>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="3" conaffinity="3" friction="1.0 0.005 0.0001" rgba="0.35 0.40 0.45 1"/>
    <camera name="front" pos="3.2 0 1.1" xyaxes="0 1 0 -0.1 0 1"/>
    <camera name="side" pos="0 -3.2 1.1" xyaxes="1 0 0 0 0.1 1"/>
    <camera name="three_quarter" pos="2.4 -2.4 1.4" xyaxes="0.7071 0.7071 0 -0.12 0.12 1"/>

    <!-- 0 pelvis: the root. Standing height of the pelvis origin: 0.975 m (feet 5 mm above the floor). -->
    <body name="pelvis" pos="0 0 0.975">
      <freejoint name="root"/>
      <camera name="follow" mode="track" pos="0 -3.2 0.1" xyaxes="1 0 0 0 0.1 1"/>
      <site name="pelvis_site" pos="0 0 0"/>
      <geom name="pelvis" type="capsule" fromto="0 -0.07 -0.02 0 0.07 -0.02" size="0.11" mass="9.6"/>

      <!-- 1 torso: abdomen joint (3 DoF) at the waist. -->
      <body name="torso" pos="0 0 0.10">
        <geom name="abdomen" type="capsule" fromto="0 -0.06 0.06 0 0.06 0.06" size="0.09" mass="8"/>
        <geom name="chest" type="capsule" fromto="0 -0.07 0.26 0 0.07 0.26" size="0.11" mass="12"/>
        <site name="chest_site" pos="0.11 0 0.26"/>

        <!-- 2 head: neck joint (3 DoF) at the base of the neck. -->
        <body name="head" pos="0 0 0.40">
          <geom name="neck" type="capsule" fromto="0 0 0.0 0 0 0.06" size="0.045" mass="0.7"/>
          <geom name="head" type="sphere" pos="0.01 0 0.15" size="0.1" mass="4.0"/>
          <camera name="egocentric" pos="0.1 0 0.16" xyaxes="0 -1 0 0 0 1" fovy="80"/>
        </body>

        <!-- 3-5 right arm (the character's right is -y). -->
        <body name="right_upper_arm" pos="0 -0.215 0.31" childclass="arm">
          <joint name="right_shoulder_roll" class="shoulder" axis="-1 0 0" range="-30 160"/>
          <joint name="right_shoulder_pitch" class="shoulder" axis="0 -1 0" range="-60 170"/>
          <geom name="right_upper_arm" type="capsule" fromto="0 0 -0.03 0 0 -0.27" size="0.045" mass="1.8"/>
          <body name="right_lower_arm" pos="0 0 -0.30">
            <joint name="right_elbow" class="elbow" axis="0 -1 0" range="0 150"/>
            <geom name="right_lower_arm" type="capsule" fromto="0 0 -0.02 0 0 -0.23" size="0.035" mass="1.1"/>
            <body name="right_hand" pos="0 0 -0.26">
              <joint name="right_wrist_pitch" class="wrist" axis="0 -1 0" range="-70 70"/>
              <geom name="right_hand" type="sphere" pos="0 0 -0.05" size="0.045" mass="0.4"/>
              <site name="right_hand_site" pos="0 0 -0.06"/>
            </body>
          </body>
        </body>

        <!-- 6-8 left arm. -->
        <body name="left_upper_arm" pos="0 0.215 0.31" childclass="arm">
          <joint name="left_shoulder_roll" class="shoulder" axis="1 0 0" range="-30 160"/>
          <joint name="left_shoulder_pitch" class="shoulder" axis="0 -1 0" range="-60 170"/>
          <geom name="left_upper_arm" type="capsule" fromto="0 0 -0.03 0 0 -0.27" size="0.045" mass="1.8"/>
          <body name="left_lower_arm" pos="0 0 -0.30">
            <joint name="left_elbow" class="elbow" axis="0 -1 0" range="0 150"/>
            <geom name="left_lower_arm" type="capsule" fromto="0 0 -0.02 0 0 -0.23" size="0.035" mass="1.1"/>
            <body name="left_hand" pos="0 0 -0.26">
              <joint name="left_wrist_pitch" class="wrist" axis="0 -1 0" range="-70 70"/>
              <geom name="left_hand" type="sphere" pos="0 0 -0.05" size="0.045" mass="0.4"/>
              <site name="left_hand_site" pos="0 0 -0.06"/>
            </body>
          </body>
        </body>
      </body>

      <!-- 9-11 right leg. Hip joint 0.90 m above the floor. -->
      <body name="right_thigh" pos="0 -0.09 -0.075">
        <joint name="right_hip_roll" class="hip" axis="-1 0 0" range="-30 45"/>
        <joint name="right_hip_pitch" class="hip" axis="0 -1 0" range="-20 120"/>
        <geom name="right_thigh" type="capsule" fromto="0 0 -0.04 0 0 -0.36" size="0.07" mass="9.7"/>
        <body name="right_shin" pos="0 0 -0.41">
          <joint name="right_knee" class="knee" axis="0 1 0" range="0 150"/>
          <geom name="right_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.35" size="0.05" mass="2.9"/>
          <body name="right_foot" pos="0 0 -0.41" childclass="ankle">
            <joint name="right_ankle" axis="0 -1 0" range="-50 30"/>
            <geom name="right_foot" type="box" pos="0.035 0 -0.055" size="0.12 0.045 0.025" mass="1.0"/>
            <site name="right_foot_site" pos="0.035 0 -0.08"/>
          </body>
        </body>
      </body>

      <!-- 12-14 left leg. -->
      <body name="left_thigh" pos="0 0.09 -0.075">
        <joint name="left_hip_roll" class="hip" axis="1 0 0" range="-30 45"/>
        <joint name="left_hip_pitch" class="hip" axis="0 -1 0" range="-20 120"/>
        <geom name="left_thigh" type="capsule" fromto="0 0 -0.04 0 0 -0.36" size="0.07" mass="9.7"/>
        <body name="left_shin" pos="0 0 -0.41">
          <joint name="left_knee" class="knee" axis="0 1 0" range="0 150"/>
          <geom name="left_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.35" size="0.05" mass="2.9"/>
          <body name="left_foot" pos="0 0 -0.41" childclass="ankle">
            <joint name="left_ankle" axis="0 -1 0" range="-50 30"/>
            <geom name="left_foot" type="box" pos="0.035 0 -0.055" size="0.12 0.045 0.025" mass="1.0"/>
            <site name="left_foot_site" pos="0.035 0 -0.08"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- PD servos, in dof order (humanoid15's gains for the same limbs). forcerange = the torque bound (N m). -->
  <actuator>
    <position name="right_shoulder_roll" joint="right_shoulder_roll" kp="100" kv="1" forcerange="-80 80"/>
    <position name="right_shoulder_pitch" joint="right_shoulder_pitch" kp="100" kv="1" forcerange="-80 80"/>
    <position name="right_elbow" joint="right_elbow" kp="80" kv="1" forcerange="-60 60"/>
    <position name="right_wrist_pitch" joint="right_wrist_pitch" kp="20" kv="0.2" forcerange="-15 15"/>
    <position name="left_shoulder_roll" joint="left_shoulder_roll" kp="100" kv="1" forcerange="-80 80"/>
    <position name="left_shoulder_pitch" joint="left_shoulder_pitch" kp="100" kv="1" forcerange="-80 80"/>
    <position name="left_elbow" joint="left_elbow" kp="80" kv="1" forcerange="-60 60"/>
    <position name="left_wrist_pitch" joint="left_wrist_pitch" kp="20" kv="0.2" forcerange="-15 15"/>
    <position name="right_hip_roll" joint="right_hip_roll" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_hip_pitch" joint="right_hip_pitch" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_knee" joint="right_knee" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_ankle" joint="right_ankle" kp="800" kv="1" forcerange="-300 300"/>
    <position name="left_hip_roll" joint="left_hip_roll" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_hip_pitch" joint="left_hip_pitch" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_knee" joint="left_knee" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_ankle" joint="left_ankle" kp="800" kv="1" forcerange="-300 300"/>
  </actuator>
</mujoco>
