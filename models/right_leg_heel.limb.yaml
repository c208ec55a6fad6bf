# The right leg held at the knee and under the heel (a caregiver's grip): thigh and shank,
# the foot welded to the shin (supine_human_heel.xml), three paddles: thigh, shank, heel.
name: right_leg_heel
noun: leg
scene: supine_human_heel.xml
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
    # reach: the heel, 0.059 m beyond the ankle along the shin, on the welded foot.
    nominal: {length: 0.41402, mass: 4.95, com_fraction: 0.5, radius: 0.0476123, reach: 0.48}
distal: {body: r_foot}
paddles:
  - {body: paddle_thigh, link: thigh, distance: 0.2, stiffness: 1000, damping: 600}
  - {body: paddle_shank, link: shank, distance: 0.198, stiffness: 1000, damping: 600}
  # Under the heel: the foot ellipsoid's lowest point, 0.074 m below the shin's axis. Its
  # wrist (pitch_stiffness, N m/rad) turns it with the shank (models/README.md, "Wrists").
  - {body: paddle_heel, link: shank, label: heel, distance: 0.473, stiffness: 1000, damping: 600, radius: 0.074,
     pitch_stiffness: 10}
start: [0.2, -0.1]
goal: [0.628, 0.385]
