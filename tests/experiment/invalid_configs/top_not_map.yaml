# expect: <top>: expected a mapping of keys
- 1
- 2
