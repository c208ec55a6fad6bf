# The right leg on three paddles: under the thigh and the shank as in the paper, and under
# the heel (the knee-and-heel support caregivers use), with the foot welded to the shin
# (models/right_leg_heel.limb.yaml, models/supine_human_heel.xml). Everything else is the
# paper's. Measured at the commit that added it (limbmpc trial --config this file):
# Goal 2 succeeds; Goal 1 fails on the heel paddle's slip (2.7 cm > 1.5 cm).
limb: right_leg_heel
protocol:
  goal: [0.471, -0.443]   # Goal 2
