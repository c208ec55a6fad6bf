# The right leg as three links, the ankle articulated: thigh, shank (the shin alone) and
# foot (supine_human_three_links.xml), three paddles: thigh, shank and one under the heel,
# on the foot. The QP runs in three joint angles (hip, knee, ankle).
name: right_leg_three_links
noun: leg
scene: supine_human_three_links.xml
base: pelvis
root_joint: root
links:
  - name: thigh
    body: r_thigh
    joint: r_hip
    joint_name: hip
    limits: [-0.785, 2.051]
    nominal: {length: 0.42672, mass: 12.3, com_fraction: 0.5, radius: 0.0618744}
  - name: shank
    body: r_shin
    joint: r_knee
    joint_name: knee
    limits: [-1.824, -0.01]
    # The shin alone (3.76 kg; the two-link leg's 4.95 kg shank includes the foot).
    nominal: {length: 0.41402, mass: 3.76, com_fraction: 0.5, radius: 0.0476123}
  - name: foot
    body: r_foot
    joint: r_ankle
    joint_name: ankle
    # The scene's ankle range (-0.410 .. 0.633 rad), 0.01 rad inside each stop.
    limits: [-0.40, 0.623]
    # The foot's centre of mass is 0.059 m beyond the ankle along the shin's axis (at
    # 0 rad) and 0.051 m off it; the planar model puts it on the axis (com_fraction
    # 0.5 of 0.118 m): a model error of 0.051 m in one lever arm, left to the MPC.
    # The heel, the ellipsoid's lowest point, is 0.074 m below the foot's axis.
    nominal: {length: 0.118, mass: 1.19, com_fraction: 0.5, radius: 0.074}
    scene_length: 0.118
paddles:
  - {body: paddle_thigh, link: thigh, distance: 0.2, stiffness: 1000, damping: 600}
  - {body: paddle_shank, link: shank, distance: 0.198, stiffness: 1000, damping: 600}
  # The heel paddle has a wrist (pitch_stiffness, N m/rad) that turns it with the foot: on the
  # heel's 2.4 cm radius of curvature a free paddle rolls (models/README.md, "Wrists").
  - {body: paddle_heel, link: foot, label: heel, distance: 0.059, stiffness: 1000, damping: 600,
     pitch_stiffness: 10}
# The paper's start and Goal 1 with the ankle at 0 rad (the foot along the shin).
start: [0.2, -0.1, -0.1]
goal: [0.628, 0.385, 0.385]
