# The right leg as three links, its ankle articulated: thigh, shank and foot, on three
# paddles (thigh, shank, and one under the heel on the foot), so that the QP runs in three
# joint angles (models/right_leg_three_links.limb.yaml, models/supine_human_three_links.xml).
# Everything else is the paper's; the goal is the paper's Goal 1 with the ankle at 0 rad.
limb: right_leg_three_links
protocol:
  goal: [0.628, 0.385, 0.385]   # Goal 1, the foot along the shank
