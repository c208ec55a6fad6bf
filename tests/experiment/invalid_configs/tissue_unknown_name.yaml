# expect: :3:11: human.tissue: must be one of none, relaxed, tensed (got 'soft')
human:
  tissue: soft
