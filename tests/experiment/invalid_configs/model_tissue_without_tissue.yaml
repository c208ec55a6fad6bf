# expect: :3:11: model.tissue: the person has no tissue (human.tissue: none)
model:
  tissue: true
