# expect: :2:8: model: expected a mapping of keys
model: 3
