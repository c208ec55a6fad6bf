# The arm's trial: the paper's protocol and controller settings on the supine
# body's right arm (models/supine_human_arm.xml; for a generated body, its own
# arm scene). Lift from just clear of the platform, elbow a little flexed, to
# the upper arm at 0.6 rad and the forearm at 1.0 rad from the platform, and
# lower it again. Everything not written here is the paper's (Fig. 2 weights
# and limits, 3 Hz, q_step, thresholds, speed, slip limit); the values below
# are the arm's defaults, spelled out so the file says what it runs.
limb: right_arm
protocol:
  start: [0.15, 0.35]   # rad: upper arm, forearm from the platform
  goal: [0.6, 1.0]
controller:
  limits:
    shoulder: [-1.047, 3.142]  # rad, the scene's range (AAOS normal values)
    elbow: [0.01, 2.618]       # rad, 0.01 short of full extension as the paper keeps the knee
paddles:
  - {link: upper_arm, distance: 0.145, stiffness: 1000, damping: 600}  # m from the shoulder
  - {link: forearm, distance: 0.13, stiffness: 1000, damping: 600}     # m from the elbow
