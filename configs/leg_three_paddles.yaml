# The right leg on three paddles: under the thigh and the shank as in the paper, and under
# the heel (the knee-and-heel support caregivers use), with the foot welded to the shin
# (models/right_leg_heel.limb.yaml, models/supine_human_heel.xml). Everything else is the
# paper's; the heel paddle's wrist turns it with the shank (the limb file's pitch_stiffness).
# results/limbs/README.md has this leg on Fig. 4's goals and Table I (scripts/limbs.sh).
limb: right_leg_heel
protocol:
  goal: [0.471, -0.443]   # Goal 2
