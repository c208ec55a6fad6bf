<!--
  limbmpc scene for the arm: the paper's supine ragdoll (models/supine_human.xml, whose header
  explains units, frames, collision bits and friction) with its right arm articulated in the
  sagittal plane and two impedance-controlled paddles under it. Everything else is that scene's:
  the same bodies, masses, inertias, platform, solver options and supports, except where the arm
  needs otherwise:
  - right arm: shoulder flexion (r_shoulder, the upper arm lifting off the platform beside the
    trunk) and elbow flexion (r_elbow), both hinges about -y like the leg's, so a positive angle
    lifts. Ranges from the American Academy of Orthopaedic Surgeons' normal values (Greene &
    Heckman, The Clinical Measurement of Joint Motion, AAOS 1994): shoulder flexion 0..180 deg
    with extension to 60 deg (-1.047..3.142 rad; the platform stops extension first), elbow
    flexion 0..150 deg (0..2.618 rad, no hyperextension). Damping 1 N m s/rad, the value of every
    hinge of the authors' ragdoll (gt-ros-pkg/hrl-haptic-manip, branch lmpc); no published
    passive moments are modelled at the shoulder or elbow.
    Segments as the ragdoll's: upper arm 2.35 kg over 0.29 m (shoulder to elbow), forearm 1.4 kg
    over 0.26 m (elbow to wrist), hand 0.5 kg welded to the forearm, its centre 0.07 m beyond the
    wrist. In the ragdoll the forearm sat 0.007 m lower and 0.01 m further out than the upper arm
    ended; here the elbow is where the upper arm ends, so the arm is one planar chain.
    Collision: ellipsoids like the leg's (the paddle rocks on one point), whose half-lengths
    exceed the segments' half-lengths by the thigh's ratio (0.24 / 0.21336).
  - the trunk loses the two supports the right arm carried: its right shoulder support moves to
    the upper body (same place), and the right leg, now welded like the left, rests on its heel.
  - paddles: 1 kg boxes, as the leg's, with a 0.10 m x 0.07 m face instead of 0.15 m x 0.104 m.
    The leg's face covers 35 % of the thigh (0.15 / 0.42672); the same share of a 0.29 m upper
    arm is 0.10 m. A 0.15 m face would reach from 0.07 m of the shoulder to 0.07 m of the elbow
    (centred at mid-segment), where the trunk and, with the elbow flexed, the forearm's paddle
    are; the width follows the arm's 0.09 m diameter (the thigh's is 0.15 m).
-->
<mujoco model="supine_human_arm">
  <compiler angle="radian" inertiafromgeom="false"/>
  <!-- Friction: elliptic cones with impratio 1000. MuJoCo's soft contacts let a body under a
       steady tangential load creep; an impratio far above 1 makes the friction rows of an
       elliptic cone much harder than the normal row, which stops the creep without the
       noslip post-pass (1.1 mm/min of trunk creep at impratio 100, 0.03 mm at 1000), and a
       paddle then sticks to the leg until |f_t| = 0.5 f_n and slides beyond, the Coulomb
       limit the paper sets. The earlier scene's pyramidal cones with noslip let a paddle
       slide at about 0.27 f_n. README, "The MuJoCo world", gives the measurements. -->
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler" cone="elliptic" impratio="1000"
          noslip_iterations="0"/>
  <size njmax="500" nconmax="200"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <map force="0.02"/>
    <scale forcewidth="0.02" contactwidth="0.04" contactheight="0.01"/>
  </visual>

  <default>
    <joint damping="1"/>
    <!-- Visual by default: seen, never collided. -->
    <geom contype="0" conaffinity="0" group="0" rgba="0.35 0.7 0.35 1"/>
    <default class="right_leg">
      <geom rgba="0.3 0.75 0.3 1"/>
    </default>
    <default class="platform_visual">
      <geom type="box" rgba="0.8 0.15 0.15 1"/>
    </default>
    <!-- Collision shapes: hidden (group 3) and analytic. -->
    <default class="support">
      <geom type="sphere" contype="2" conaffinity="0" group="3" condim="3" friction="1.0 0.005 0.0001"
            rgba="0.9 0.9 0.2 0.5"/>
    </default>
    <!-- The right leg is seen and collides as it is: ellipsoids (see above). -->
    <default class="leg_collision">
      <geom type="ellipsoid" contype="2" conaffinity="4" condim="3" friction="0.5 0.005 0.0001"
            rgba="0.3 0.75 0.3 1"/>
    </default>
    <default class="paddle">
      <geom type="box" size="0.075 0.052 0.005" contype="4" conaffinity="0" condim="3" friction="0.5 0.005 0.0001"
            rgba="0.95 0.95 0.95 1"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="0.3 -2 2.5" dir="0 0.6 -0.8" diffuse="0.8 0.8 0.8"/>
    <light name="fill" pos="-1 -1 2" dir="0.3 0.3 -0.9" diffuse="0.3 0.3 0.3"/>
    <camera name="side" pos="0.1 -2.0 0.28" xyaxes="1 0 0 0 0.08 1" fovy="38"/>

    <!-- Red support platform, top surface at z = 0: two visual blocks (trunk, legs) and the
         plane the body collides with. -->
    <geom name="platform_trunk" class="platform_visual" size="0.5 0.4 0.2" pos="-0.48 0 -0.2"/>
    <geom name="platform_legs" class="platform_visual" size="0.55 0.3 0.2" pos="0.57 0 -0.2"/>
    <geom name="platform" type="plane" size="1.1 0.4 0.01" contype="1" conaffinity="2" group="3" condim="3"
          friction="1.0 0.005 0.0001" rgba="0.8 0.15 0.15 0.3"/>

    <!-- Lower body (pelvis), 9.7 kg. Hip joints 0.0864 m either side of the midline,
         0.1 m above the platform. -->
    <body name="pelvis" pos="0 0 0.1">
      <freejoint name="root"/>
      <inertial pos="-0.06 0 0" mass="9.7" diaginertia="0.075466 0.042874 0.07954000000000001"/>
      <geom name="pelvis" type="ellipsoid" size="0.11 0.17 0.1" pos="-0.06 0 0"/>

      <body name="middle_body" pos="-0.3 0 0">
        <inertial pos="0 0 0" mass="14.2" diaginertia="0.10110400000000001 0.084064 0.128368"/>
        <geom name="middle_body" type="ellipsoid" size="0.14 0.16 0.1"/>
      </body>
      <body name="upper_body" pos="-0.55 0 0">
        <inertial pos="0 0 0" mass="12.82" diaginertia="0.11820040000000001 0.06897160000000001 0.135892"/>
        <geom name="upper_body" type="ellipsoid" size="0.13 0.19 0.1"/>
        <!-- The right shoulder's trunk support, where the right upper arm carried it. -->
        <geom name="support_r_shoulder" class="support" size="0.045" pos="-0.05 -0.22 -0.055"/>
      </body>
      <body name="neck" pos="-0.72 0 0">
        <inertial pos="0 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" mass="1.03" diaginertia="0.0025703181818181823 0.0025703181818181823 0.0011704545454545455"/>
        <geom name="neck" type="capsule" fromto="0.04 0 0 -0.04 0 0" size="0.05"/>
      </body>
      <body name="head" pos="-0.86 0 0.005">
        <inertial pos="0 0 0" mass="6.02" diaginertia="0.0185717 0.025434499999999992 0.022273999999999995"/>
        <geom name="head" type="ellipsoid" size="0.11 0.08 0.095"/>
      </body>

      <!-- Arms lie beside the trunk, palms down. Each upper arm carries two of the trunk's
           supports, at the shoulder and the elbow end (spheres of the arm's radius), where
           the earlier scene's arm-platform contacts were. -->
      <!-- Right arm: the one the robot lifts. -->
      <body name="r_upper_arm" pos="-0.6 -0.22 -0.055" childclass="right_leg">
        <joint name="r_shoulder" type="hinge" axis="0 -1 0" range="-1.047 3.142" limited="true"/>
        <inertial pos="0.145 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="2.35" diaginertia="0.025399835119047615 0.025399835119047615 0.0022977964285714283"/>
        <geom name="r_upper_arm" class="leg_collision" size="0.163125 0.045 0.045" pos="0.145 0 0"/>
        <body name="r_forearm" pos="0.29 0 0">
          <joint name="r_elbow" type="hinge" axis="0 -1 0" range="0 2.618" limited="true"/>
          <inertial pos="0.13 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="1.4" diaginertia="0.011859945579399143 0.011859945579399143 0.0009778296995708153"/>
          <geom name="r_forearm" class="leg_collision" size="0.14625 0.038 0.038" pos="0.13 0 0"/>
          <body name="r_hand" pos="0.26 0 0">
            <inertial pos="0.07 0 0" mass="0.5" diaginertia="0.000265 0.0008725 0.0010125"/>
            <!-- The hand only ever meets the platform (conaffinity 0: no paddle). -->
            <geom name="r_hand" class="leg_collision" conaffinity="0" size="0.09 0.045 0.025" pos="0.07 0 0"/>
          </body>
        </body>
      </body>
      <body name="l_upper_arm" pos="-0.6 0.22 -0.055">
        <inertial pos="0.145 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="2.35" diaginertia="0.025399835119047615 0.025399835119047615 0.0022977964285714283"/>
        <geom name="l_upper_arm" type="capsule" fromto="0 0 0 0.29 0 0" size="0.045"/>
        <geom name="support_l_shoulder" class="support" size="0.045" pos="0 0 0"/>
        <geom name="support_l_elbow" class="support" size="0.045" pos="0.29 0 0"/>
      </body>
      <body name="l_forearm" pos="-0.31 0.23 -0.062">
        <inertial pos="0.13 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="1.4" diaginertia="0.011859945579399143 0.011859945579399143 0.0009778296995708153"/>
        <geom name="l_forearm" type="capsule" fromto="0 0 0 0.26 0 0" size="0.038"/>
      </body>
      <body name="l_hand" pos="0.02 0.235 -0.075">
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.000265 0.0008725 0.0010125"/>
        <geom name="l_hand" type="ellipsoid" size="0.09 0.045 0.025"/>
      </body>

      <!-- Left leg, welded, resting on its heel: the fifth support, a sphere whose lowest
           point is the heel ellipsoid's. -->
      <body name="l_thigh" pos="0 0.0864 0" euler="0 0.03 0">
        <inertial pos="0.21336 0 0" mass="12.3" diaginertia="0.025212540000000006 0.15307104 0.15553350000000002"/>
        <geom name="l_thigh" type="ellipsoid" size="0.24 0.075 0.068" pos="0.21336 0 0"/>
        <body name="l_shin" pos="0.42672 0 0">
          <inertial pos="0.20701 0 0" mass="3.76" diaginertia="0.0037600000000000008 0.03995 0.03995"/>
          <geom name="l_shin" type="ellipsoid" size="0.225 0.05 0.05" pos="0.20701 0 0"/>
          <body name="l_foot" pos="0.41402 0 0">
            <inertial pos="0.059 0 0.051" mass="1.19" diaginertia="0.0042007 0.004438699999999999 0.0012018999999999999"/>
            <geom name="l_foot" type="ellipsoid" size="0.055 0.045 0.125" pos="0.059 0 0.051"/>
            <geom name="support_l_heel" class="support" size="0.05" pos="0.058226 0 -0.024012"/>
          </body>
        </body>
      </body>

      <!-- Right leg, welded like the left one, resting on its heel. -->
      <body name="r_thigh" pos="0 -0.0864 0" euler="0 0.03 0">
        <inertial pos="0.21336 0 0" mass="12.3" diaginertia="0.025212540000000006 0.15307104 0.15553350000000002"/>
        <geom name="r_thigh" type="ellipsoid" size="0.24 0.075 0.068" pos="0.21336 0 0"/>
        <body name="r_shin" pos="0.42672 0 0">
          <inertial pos="0.20701 0 0" mass="3.76" diaginertia="0.0037600000000000008 0.03995 0.03995"/>
          <geom name="r_shin" type="ellipsoid" size="0.225 0.05 0.05" pos="0.20701 0 0"/>
          <body name="r_foot" pos="0.41402 0 0">
            <inertial pos="0.059 0 0.051" mass="1.19" diaginertia="0.0042007 0.004438699999999999 0.0012018999999999999"/>
            <geom name="r_foot" type="ellipsoid" size="0.055 0.045 0.125" pos="0.059 0 0.051"/>
            <geom name="support_r_heel" class="support" size="0.05" pos="0.058226 0 -0.024012"/>
          </body>
        </body>
      </body>

    </body>

    <!-- Paddles: 1 kg boxes with a 0.10 m x 0.07 m contact face (0.01 m thick), each on a
         horizontal slide, a vertical slide and an unactuated hinge about the lateral axis, in the
         right arm's plane. The trial places them under the arm from code. -->
    <body name="paddle_upper_arm" pos="-0.455 -0.22 -0.1">
      <joint name="paddle_upper_arm_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="paddle_upper_arm_z" type="slide" axis="0 0 1" damping="0"/>
      <joint name="paddle_upper_arm_pitch" type="hinge" axis="0 -1 0" damping="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.00041666666666666664 0.0008416666666666667 0.0012416666666666667"/>
      <geom name="paddle_upper_arm" class="paddle" size="0.05 0.035 0.005"/>
    </body>
    <body name="paddle_forearm" pos="-0.18 -0.22 -0.1">
      <joint name="paddle_forearm_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="paddle_forearm_z" type="slide" axis="0 0 1" damping="0"/>
      <joint name="paddle_forearm_pitch" type="hinge" axis="0 -1 0" damping="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.00041666666666666664 0.0008416666666666667 0.0012416666666666667"/>
      <geom name="paddle_forearm" class="paddle" size="0.05 0.035 0.005"/>
    </body>
  </worldbody>
</mujoco>
