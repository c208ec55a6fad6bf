# expect: :3:16: model.mass_scale: must be > 0 (got .nan)
model:
  mass_scale:  .nan
