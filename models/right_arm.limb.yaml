# The person's right arm in supine_human_arm.xml (the arm articulated, both legs welded):
# upper arm and forearm, the hand welded to the forearm. Keys: models/README.md.
name: right_arm
noun: arm
scene: supine_human_arm.xml
base: pelvis
root_joint: root
links:
  # Nominal links: the ragdoll's segments, upper arm 2.35 kg over 0.29 m; forearm 1.4 kg
  # and hand 0.5 kg over 0.26 m, lumped where their centre of mass is (the hand's centre
  # 0.07 m beyond the wrist); contact radii the scene's ellipsoids at mid-segment. The
  # MPC's limits: the scene's shoulder range and the elbow's kept 0.01 rad from full
  # extension, as the paper keeps the knee.
  - name: upper_arm
    body: r_upper_arm
    joint: r_shoulder
    joint_name: shoulder
    limits: [-1.047, 3.142]
    nominal: {length: 0.29, mass: 2.35, com_fraction: 0.5, radius: 0.045}
  - name: forearm
    body: r_forearm
    joint: r_elbow
    joint_name: elbow
    limits: [0.01, 2.618]
    nominal: {length: 0.26, mass: 1.9, com_fraction: 0.7024291497975709, radius: 0.038}
distal: {body: r_hand}
# Mid-segment paddles (the scene's ellipsoid centres).
paddles:
  - {body: paddle_upper_arm, link: upper_arm, distance: 0.145, stiffness: 1000, damping: 600}
  - {body: paddle_forearm, link: forearm, distance: 0.13, stiffness: 1000, damping: 600}
start: [0.15, 0.35]   # lifted just clear of the platform, elbow a little flexed
goal: [0.6, 1.0]
generated: arm
