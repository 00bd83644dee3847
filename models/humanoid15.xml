<!-- humanoid15: the GROVE humanoid (Grove Studio, written for this project).

     15 bodies in SMPL_BONE_ORDER_NAMES order (seed 000 B.1): MJCF bodies are numbered in
     depth-first document order, so the nesting below yields exactly
       0 pelvis  1 torso  2 head  3 right_upper_arm  4 right_lower_arm  5 right_hand
       6 left_upper_arm  7 left_lower_arm  8 left_hand  9 right_thigh  10 right_shin
       11 right_foot  12 left_thigh  13 left_shin  14 left_foot
     z up, x forward, y to the character's left. Free root on the pelvis.
     28 actuated hinge DoF: abdomen 3, neck 3, shoulders 3+3, elbows 1+1, hips 3+3,
     knees 1+1, ankles 3+3. Hands are welded to the forearms (no joint).

     About 1.72 m tall, 68 kg; segment masses follow de Leva (1996) fractions: head 6.9%,
     trunk 43% (torso 29%, pelvis 14%), upper arm 2.7%, forearm 1.6%, hand 0.6%, thigh 14.2%,
     shank 4.3%, foot 1.5%.

     Actuators are PD servos (position actuators, kp/kv, forcerange), applied by the World as
     explicit torques tau = kp (q* - q) - kv qd clamped to forcerange (seed 002 eq. 8). Their
     ctrlrange is omitted on purpose: targets are joint angles, clamped to the joint range.
     Gains are chosen for explicit PD at 120 Hz physics: h^2 * sum(kp) / I stays well below 4
     for the lightest body each joint touches (pelvis, feet); most damping is the joints'
     passive damping, which the World integrates implicitly, plus armature.

     Sign conventions (right-handed about the named axis, body frame at the defined pose):
       hip_y / shoulder_y < 0 swings the limb forward; knee > 0 bends the knee;
       elbow (axis -y) > 0 bends the elbow; abdomen_y > 0 bends forward; ankle_y > 0 points toes down.
-->
<mujoco model="humanoid15">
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
        <joint name="abdomen_x" class="spine" axis="1 0 0" range="-35 35"/>
        <joint name="abdomen_y" class="spine" axis="0 1 0" range="-30 75"/>
        <joint name="abdomen_z" class="spine" axis="0 0 1" range="-45 45"/>
        <geom name="abdomen" type="capsule" fromto="0 -0.06 0.06 0 0.06 0.06" size="0.09" mass="8"/>
        <geom name="chest" type="capsule" fromto="0 -0.07 0.26 0 0.07 0.26" size="0.11" mass="12"/>
        <site name="chest_site" pos="0.11 0 0.26"/>

        <!-- 2 head: neck joint (3 DoF) at the base of the neck. -->
        <body name="head" pos="0 0 0.40">
          <joint name="neck_x" class="neck" axis="1 0 0" range="-40 40"/>
          <joint name="neck_y" class="neck" axis="0 1 0" range="-45 60"/>
          <joint name="neck_z" class="neck" axis="0 0 1" range="-70 70"/>
          <geom name="neck" type="capsule" fromto="0 0 0.0 0 0 0.06" size="0.045" mass="0.7"/>
          <geom name="head" type="sphere" pos="0.01 0 0.15" size="0.1" mass="4.0"/>
          <camera name="egocentric" pos="0.1 0 0.16" xyaxes="0 -1 0 0 0 1" fovy="80"/>
        </body>

        <!-- 3-5 right arm (the character's right is -y). -->
        <body name="right_upper_arm" pos="0 -0.215 0.31" childclass="arm">
          <joint name="right_shoulder_x" class="shoulder" axis="1 0 0" range="-160 30"/>
          <joint name="right_shoulder_y" class="shoulder" axis="0 1 0" range="-170 60"/>
          <joint name="right_shoulder_z" class="shoulder" axis="0 0 1" range="-90 90"/>
          <geom name="right_upper_arm" type="capsule" fromto="0 0 -0.03 0 0 -0.27" size="0.045" mass="1.8"/>
          <body name="right_lower_arm" pos="0 0 -0.30">
            <joint name="right_elbow" class="elbow" axis="0 -1 0" range="0 150"/>
            <geom name="right_lower_arm" type="capsule" fromto="0 0 -0.02 0 0 -0.23" size="0.035" mass="1.1"/>
            <body name="right_hand" pos="0 0 -0.26">
              <geom name="right_hand" type="sphere" pos="0 0 -0.05" size="0.045" mass="0.4"/>
              <site name="right_hand_site" pos="0 0 -0.06"/>
            </body>
          </body>
        </body>

        <!-- 6-8 left arm. -->
        <body name="left_upper_arm" pos="0 0.215 0.31" childclass="arm">
          <joint name="left_shoulder_x" class="shoulder" axis="1 0 0" range="-30 160"/>
          <joint name="left_shoulder_y" class="shoulder" axis="0 1 0" range="-170 60"/>
          <joint name="left_shoulder_z" class="shoulder" axis="0 0 1" range="-90 90"/>
          <geom name="left_upper_arm" type="capsule" fromto="0 0 -0.03 0 0 -0.27" size="0.045" mass="1.8"/>
          <body name="left_lower_arm" pos="0 0 -0.30">
            <joint name="left_elbow" class="elbow" axis="0 -1 0" range="0 150"/>
            <geom name="left_lower_arm" type="capsule" fromto="0 0 -0.02 0 0 -0.23" size="0.035" mass="1.1"/>
            <body name="left_hand" pos="0 0 -0.26">
              <geom name="left_hand" type="sphere" pos="0 0 -0.05" size="0.045" mass="0.4"/>
              <site name="left_hand_site" pos="0 0 -0.06"/>
            </body>
          </body>
        </body>
      </body>

      <!-- 9-11 right leg. Hip joint 0.90 m above the floor. -->
      <body name="right_thigh" pos="0 -0.09 -0.075">
        <joint name="right_hip_x" class="hip" axis="1 0 0" range="-45 30"/>
        <joint name="right_hip_y" class="hip" axis="0 1 0" range="-120 20"/>
        <joint name="right_hip_z" class="hip" axis="0 0 1" range="-45 45"/>
        <geom name="right_thigh" type="capsule" fromto="0 0 -0.04 0 0 -0.36" size="0.07" mass="9.7"/>
        <body name="right_shin" pos="0 0 -0.41">
          <joint name="right_knee" class="knee" axis="0 1 0" range="0 150"/>
          <geom name="right_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.35" size="0.05" mass="2.9"/>
          <body name="right_foot" pos="0 0 -0.41" childclass="ankle">
            <joint name="right_ankle_x" axis="1 0 0" range="-30 30"/>
            <joint name="right_ankle_y" axis="0 1 0" range="-30 50"/>
            <joint name="right_ankle_z" axis="0 0 1" range="-30 30"/>
            <geom name="right_foot" type="box" pos="0.035 0 -0.055" size="0.12 0.045 0.025" mass="1.0"/>
            <site name="right_foot_site" pos="0.035 0 -0.08"/>
          </body>
        </body>
      </body>

      <!-- 12-14 left leg. -->
      <body name="left_thigh" pos="0 0.09 -0.075">
        <joint name="left_hip_x" class="hip" axis="1 0 0" range="-30 45"/>
        <joint name="left_hip_y" class="hip" axis="0 1 0" range="-120 20"/>
        <joint name="left_hip_z" class="hip" axis="0 0 1" range="-45 45"/>
        <geom name="left_thigh" type="capsule" fromto="0 0 -0.04 0 0 -0.36" size="0.07" mass="9.7"/>
        <body name="left_shin" pos="0 0 -0.41">
          <joint name="left_knee" class="knee" axis="0 1 0" range="0 150"/>
          <geom name="left_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.35" size="0.05" mass="2.9"/>
          <body name="left_foot" pos="0 0 -0.41" childclass="ankle">
            <joint name="left_ankle_x" axis="1 0 0" range="-30 30"/>
            <joint name="left_ankle_y" axis="0 1 0" range="-30 50"/>
            <joint name="left_ankle_z" axis="0 0 1" range="-30 30"/>
            <geom name="left_foot" type="box" pos="0.035 0 -0.055" size="0.12 0.045 0.025" mass="1.0"/>
            <site name="left_foot_site" pos="0.035 0 -0.08"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- PD servos, in dof order. forcerange = the torque bound (N m). -->
  <actuator>
    <position name="abdomen_x" joint="abdomen_x" kp="300" kv="5" forcerange="-250 250"/>
    <position name="abdomen_y" joint="abdomen_y" kp="300" kv="5" forcerange="-250 250"/>
    <position name="abdomen_z" joint="abdomen_z" kp="200" kv="5" forcerange="-200 200"/>
    <position name="neck_x" joint="neck_x" kp="60" kv="1" forcerange="-50 50"/>
    <position name="neck_y" joint="neck_y" kp="60" kv="1" forcerange="-50 50"/>
    <position name="neck_z" joint="neck_z" kp="40" kv="0.5" forcerange="-50 50"/>
    <position name="right_shoulder_x" joint="right_shoulder_x" kp="100" kv="1" forcerange="-80 80"/>
    <position name="right_shoulder_y" joint="right_shoulder_y" kp="100" kv="1" forcerange="-80 80"/>
    <position name="right_shoulder_z" joint="right_shoulder_z" kp="60" kv="0.5" forcerange="-60 60"/>
    <position name="right_elbow" joint="right_elbow" kp="80" kv="1" forcerange="-60 60"/>
    <position name="left_shoulder_x" joint="left_shoulder_x" kp="100" kv="1" forcerange="-80 80"/>
    <position name="left_shoulder_y" joint="left_shoulder_y" kp="100" kv="1" forcerange="-80 80"/>
    <position name="left_shoulder_z" joint="left_shoulder_z" kp="60" kv="0.5" forcerange="-60 60"/>
    <position name="left_elbow" joint="left_elbow" kp="80" kv="1" forcerange="-60 60"/>
    <position name="right_hip_x" joint="right_hip_x" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_hip_y" joint="right_hip_y" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_hip_z" joint="right_hip_z" kp="200" kv="2" forcerange="-200 200"/>
    <position name="right_knee" joint="right_knee" kp="500" kv="4" forcerange="-300 300"/>
    <position name="right_ankle_x" joint="right_ankle_x" kp="600" kv="1" forcerange="-300 300"/>
    <position name="right_ankle_y" joint="right_ankle_y" kp="800" kv="1" forcerange="-300 300"/>
    <position name="right_ankle_z" joint="right_ankle_z" kp="300" kv="1" forcerange="-150 150"/>
    <position name="left_hip_x" joint="left_hip_x" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_hip_y" joint="left_hip_y" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_hip_z" joint="left_hip_z" kp="200" kv="2" forcerange="-200 200"/>
    <position name="left_knee" joint="left_knee" kp="500" kv="4" forcerange="-300 300"/>
    <position name="left_ankle_x" joint="left_ankle_x" kp="600" kv="1" forcerange="-300 300"/>
    <position name="left_ankle_y" joint="left_ankle_y" kp="800" kv="1" forcerange="-300 300"/>
    <position name="left_ankle_z" joint="left_ankle_z" kp="300" kv="1" forcerange="-150 150"/>
  </actuator>
</mujoco>
