# expect: :3:10: scene.model: not a file:
scene:
  model: .
