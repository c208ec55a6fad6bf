# expect: :2:19: scene.timestep: too stiff for the explicit integrator
scene: {timestep: 0.009}
protocol: {}
