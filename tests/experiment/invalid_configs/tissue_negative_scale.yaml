# expect: :4:17: human.tissue_scale: must be in [0.001, 1000] (got -2)
human:
  tissue: relaxed
  tissue_scale: -2
