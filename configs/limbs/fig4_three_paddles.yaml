# Fig. 4's 25 goals (configs/paper_fig4.yaml) for the leg on three paddles (thigh, shank
# and heel: configs/leg_three_paddles.yaml).
limb: right_leg_heel
sweep:
  goals:
    - {name: t0.157_s-0.6, q: [0.157, -0.6]}
    - {name: t0.157_s-0.44, q: [0.157, -0.44]}
    - {name: t0.157_s-0.28, q: [0.157, -0.28]}
    - {name: t0.157_s-0.12, q: [0.157, -0.12]}
    - {name: t0.157_s0.05, q: [0.157, 0.05]}
    - {name: t0.314_s-0.6, q: [0.314, -0.6]}
    - {name: t0.314_s-0.4, q: [0.314, -0.4]}
    - {name: t0.314_s-0.2, q: [0.314, -0.2]}
    - {name: t0.314_s0.0, q: [0.314, 0.0]}
    - {name: t0.314_s0.2, q: [0.314, 0.2]}
    - {name: t0.471_s-0.6, q: [0.471, -0.6]}
    - {name: goal2, q: [0.471, -0.443]}
    - {name: t0.471_s-0.2, q: [0.471, -0.2]}
    - {name: t0.471_s0.1, q: [0.471, 0.1]}
    - {name: t0.471_s0.35, q: [0.471, 0.35]}
    - {name: t0.628_s-0.6, q: [0.628, -0.6]}
    - {name: t0.628_s-0.3, q: [0.628, -0.3]}
    - {name: t0.628_s0.0, q: [0.628, 0.0]}
    - {name: goal1, q: [0.628, 0.385]}
    - {name: t0.628_s0.55, q: [0.628, 0.55]}
    - {name: t0.785_s-0.6, q: [0.785, -0.6]}
    - {name: t0.785_s-0.3, q: [0.785, -0.3]}
    - {name: t0.785_s0.0, q: [0.785, 0.0]}
    - {name: t0.785_s0.35, q: [0.785, 0.35]}
    - {name: t0.785_s0.7, q: [0.785, 0.7]}
  group_by: none
