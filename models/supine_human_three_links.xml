<!--
  The three-link leg (models/right_leg_three_links.limb.yaml): this scene is supine_human.xml
  with the right foot a link of its own (ankle hinged, the foot collides with paddles: contype
  2 / conaffinity 4 like thigh and shin) and a third paddle, paddle_heel, under the heel.

  limbmpc scene: a supine 50th-percentile male ragdoll on a red support platform, and two
  impedance-controlled paddles under the right leg (Chow & Kemp, Sec. IV; segment masses
  and joint ranges from the authors' Gazebo model in their public repository
  gt-ros-pkg/hrl-haptic-manip, branch lmpc; configs/README.md, "Sources", lists them).

  Units: metres, kilograms, seconds. World frame: x points distally along the platform
  (head at -x, feet at +x), z up, y to the person's left. The right leg moves in the x-z
  plane; its hinges turn about -y, so a positive angle lifts the leg.

  What is passive: the pelvis has a free joint (the body is not welded to the world: it
  rests on the platform under gravity and friction). Trunk, neck, head, arms and the left
  leg are welded to the pelvis (child bodies without joints), so the body is one rigid
  trunk plus the right leg's hip, knee and ankle hinges.

  Mass and inertia are given per body (<inertial>), equal to what MuJoCo computed from the
  ellipsoid and capsule shapes of the scene before (commit 17715cc, kept as
  bench/scenes/supine_human_17715cc.xml; test Scene.InertiasEqualTheEarlierScene). So a
  shape is free to be seen, or to collide, or both:
  - visual only (group 0, contype = conaffinity = 0): the trunk, head, arms and left leg
    as people expect to see them, and the platform's two red blocks; free in the step;
  - collision only (group 3, hidden): the platform is a plane, and the rigid trunk rests on
    five spheres where the earlier scene's load-carrying contacts were (both upper arms at
    the shoulder and the elbow end, the left heel): sphere-plane, analytic, five contacts
    instead of nine;
  - both: the right leg's ellipsoids (against the plane and the paddles) and the paddle
    boxes. Capsules would collide analytically, but a paddle then lies flat on a line of
    the leg (two contacts, no rolling) where on the ellipsoid it rocks on one point; that
    changed the closed loop (four of Table I's holds oscillated) and saved nothing, since
    the line contact doubled the paddles' constraint rows. README, "The MuJoCo world".
  Collision bits: platform contype 1 / conaffinity 2; trunk supports 2 / 0 (platform only);
  right thigh and shin 2 / 4 (platform and paddles), foot 2 / 0; paddles 4 / 0 (the right
  leg only). Nothing else can collide, so no pair that cannot touch is ever tested.
  Friction: platform and trunk 1.0, right leg and paddles 0.5 (MuJoCo takes the larger of
  a pair: 0.5 between paddle and leg, the paper's value).

  Set from code, not here: paddle stiffness and damping (the impedance controller), the
  paddle hinge damping (dof_damping), gravity, the timestep and, if the config says so,
  noslip_iterations (off here: see the option below).
-->
<mujoco model="supine_human_three_links">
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
      <body name="r_upper_arm" pos="-0.6 -0.22 -0.055">
        <inertial pos="0.145 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="2.35" diaginertia="0.025399835119047615 0.025399835119047615 0.0022977964285714283"/>
        <geom name="r_upper_arm" type="capsule" fromto="0 0 0 0.29 0 0" size="0.045"/>
        <geom name="support_r_shoulder" class="support" size="0.045" pos="0 0 0"/>
        <geom name="support_r_elbow" class="support" size="0.045" pos="0.29 0 0"/>
      </body>
      <body name="r_forearm" pos="-0.31 -0.23 -0.062">
        <inertial pos="0.13 0 0" quat="0.7071067811865476 0 -0.7071067811865475 0" mass="1.4" diaginertia="0.011859945579399143 0.011859945579399143 0.0009778296995708153"/>
        <geom name="r_forearm" type="capsule" fromto="0 0 0 0.26 0 0" size="0.038"/>
      </body>
      <body name="r_hand" pos="0.02 -0.235 -0.075">
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.000265 0.0008725 0.0010125"/>
        <geom name="r_hand" type="ellipsoid" size="0.09 0.045 0.025"/>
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

      <!-- Right leg: the one the robot lifts. Thigh 12.3 kg over 0.42672 m, shin 3.76 kg
           over 0.41402 m, foot 1.19 kg with its centre of mass 0.059 m beyond the ankle
           and 0.051 m off the shin axis. Ranges: hip -0.785..2.051 rad (thigh from the
           pelvis), knee flexion 0..1.824 rad (shank relative to thigh -1.824..0), ankle
           -0.410..0.633 rad. Damping 1 N m s/rad on each. -->
      <body name="r_thigh" pos="0 -0.0864 0" childclass="right_leg">
        <joint name="r_hip" type="hinge" axis="0 -1 0" range="-0.785 2.051" limited="true"/>
        <inertial pos="0.21336 0 0" mass="12.3" diaginertia="0.025212540000000006 0.15307104 0.15553350000000002"/>
        <geom name="r_thigh" class="leg_collision" size="0.24 0.075 0.068" pos="0.21336 0 0"/>
        <body name="r_shin" pos="0.42672 0 0">
          <joint name="r_knee" type="hinge" axis="0 -1 0" range="-1.824 0" limited="true"/>
          <inertial pos="0.20701 0 0" mass="3.76" diaginertia="0.0037600000000000008 0.03995 0.03995"/>
          <geom name="r_shin" class="leg_collision" size="0.225 0.05 0.05" pos="0.20701 0 0"/>
          <body name="r_foot" pos="0.41402 0 0">
            <joint name="r_ankle" type="hinge" axis="0 -1 0" range="-0.410 0.633" limited="true"/>
            <inertial pos="0.059 0 0.051" mass="1.19" diaginertia="0.0042007 0.004438699999999999 0.0012018999999999999"/>
            <!-- The foot is the limb's third link: the heel paddle presses on it. -->
            <geom name="r_foot" class="leg_collision" size="0.055 0.045 0.125" pos="0.059 0 0.051"/>
          </body>
        </body>
      </body>
    </body>

    <!-- Paddles: 1 kg boxes with a 0.15 m x 0.104 m contact face (0.01 m thick), each on a
         horizontal slide, a vertical slide and an unactuated hinge about the lateral axis.
         The body origin is the box centre and the hinge; the trial places the paddles
         under the leg from code (0.2 m from the hip, 0.198 m from the knee). -->
    <body name="paddle_thigh" pos="0.2 -0.0864 -0.1">
      <joint name="paddle_thigh_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="paddle_thigh_z" type="slide" axis="0 0 1" damping="0"/>
      <joint name="paddle_thigh_pitch" type="hinge" axis="0 -1 0" damping="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.0009096666666666666 0.0018833333333333332 0.0027763333333333333"/>
      <geom name="paddle_thigh" class="paddle"/>
    </body>
    <body name="paddle_shank" pos="0.62 -0.0864 -0.1">
      <joint name="paddle_shank_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="paddle_shank_z" type="slide" axis="0 0 1" damping="0"/>
      <joint name="paddle_shank_pitch" type="hinge" axis="0 -1 0" damping="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.0009096666666666666 0.0018833333333333332 0.0027763333333333333"/>
      <geom name="paddle_shank" class="paddle"/>
    </body>
    <body name="paddle_heel" pos="0.95 -0.0864 -0.1">
      <joint name="paddle_heel_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="paddle_heel_z" type="slide" axis="0 0 1" damping="0"/>
      <joint name="paddle_heel_pitch" type="hinge" axis="0 -1 0" damping="0"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.0009096666666666666 0.0018833333333333332 0.0027763333333333333"/>
      <geom name="paddle_heel" class="paddle"/>
    </body>
  </worldbody>
</mujoco>
