# The paper's limb: the right leg of supine_human.xml, thigh and shank (the foot hinged
# at the ankle, lumped into the shank by the controller's model), one paddle under
# each link. Keys: models/README.md.
name: right_leg
noun: leg
scene: supine_human.xml
base: pelvis
root_joint: root
links:
  # The controller's nominal links are the paper's (Sec. IV-A, IV-D): a 50th-percentile
  # male's thigh, 0.42672 m and 12.3 kg, and shank with foot, 0.41402 m and 4.95 kg,
  # centres of mass at mid-link, contact radii those of the ragdoll's ellipsoids at the
  # paddles. The MPC's joint limits (Eq. 10) are the ragdoll's hip range and the knee's,
  # kept 0.01 rad from full extension (Sec. V-A: q_s,rel,max = -0.01 rad).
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
    nominal: {length: 0.41402, mass: 4.95, com_fraction: 0.5, radius: 0.0476123}
distal: {body: r_foot, joint: r_ankle}
# 0.2 m distal from the hip and 0.198 m distal from the knee (Sec. IV-D); K = 1000 I N/m,
# D = 600 I N s/m (Sec. IV-C).
paddles:
  - {body: paddle_thigh, link: thigh, distance: 0.2, stiffness: 1000, damping: 600}
  - {body: paddle_shank, link: shank, distance: 0.198, stiffness: 1000, damping: 600}
start: [0.2, -0.1]     # Sec. IV-D
goal: [0.628, 0.385]   # Goal 1, Sec. V-B
generated: leg
leg_passive: true
