# expect: :4:17: human.tissue_scale: must be in [0.001, 1000] (got .inf)
human:
  tissue: relaxed
  tissue_scale: .inf
