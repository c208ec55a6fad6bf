# expect: :3:15: model.mass_scale: gives link 'thigh' the mass inf (must be finite and > 0)
model:
  mass_scale: 1e308
