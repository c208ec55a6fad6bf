# Hock & Schittkowski problem 35 as a limbmpc QP file (optimum x = (4/3, 7/9, 4/9)).
H: [[4, 2, 2], [2, 4, 0], [2, 0, 2]]
g: [-8, -6, -4]
A: [[1, 1, 2]]
l: [-.inf]
u: [3]
lb: [0, 0, 0]
ub: [.inf, null, .inf]
