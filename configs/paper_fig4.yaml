# Paper Fig. 4: 25 distinct goal configurations with the nominal controller
# (K = 1000 N/m, D = 600 N s/m, the model equal to the leg's nominal values).
#
# The paper does not list its points. Ours: five thigh goals from 0.157 rad
# upward in 0.157 rad steps, as the paper's text describes its rows, and five
# shank goals per row spread from -0.6 rad up to just below the
# hyperextension line (shank - thigh <= -0.01 rad, the red line of Fig. 4),
# with Goal 1 (0.628, 0.385) and Goal 2 (0.471, -0.443) in their rows. The
# lowest shank goals of the low thigh rows are where the platform is.
sweep:
  goals:
    - [0.157, -0.6]
    - [0.157, -0.44]
    - [0.157, -0.28]
    - [0.157, -0.12]
    - [0.157, 0.05]
    - [0.314, -0.6]
    - [0.314, -0.4]
    - [0.314, -0.2]
    - [0.314, 0.0]
    - [0.314, 0.2]
    - [0.471, -0.6]
    - {name: goal2, q: [0.471, -0.443]}
    - [0.471, -0.2]
    - [0.471, 0.1]
    - [0.471, 0.35]
    - [0.628, -0.6]
    - [0.628, -0.3]
    - [0.628, 0.0]
    - {name: goal1, q: [0.628, 0.385]}
    - [0.628, 0.55]
    - [0.785, -0.6]
    - [0.785, -0.3]
    - [0.785, 0.0]
    - [0.785, 0.35]
    - [0.785, 0.7]
  group_by: none
