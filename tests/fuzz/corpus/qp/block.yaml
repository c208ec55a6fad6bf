# block style
H:
  - [1, 0]
  - [0, 1]
g: [0.5, ~]
lb: [-1, -1]
