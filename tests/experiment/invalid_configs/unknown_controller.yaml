# expect: :3:9: controller.type: must be one of adaptive_mpc, horizon_mpc, kinematic, paper_mpc, paper_mpc_no_force_cost, paper_mpc_no_friction_cone, paper_mpc_no_normal_band, paper_mpc_no_step_limit, tracking_mpc, velocity_mpc (got 'pid')
controller:
  type: pid
