# Seed case: a sphere of radius 1 whose centre lies at distance a = 6 above
# the centre of a square of side b = 6 (on the square's normal).
# Source: Howell catalog C-121 (sphere to rectangle, corner on the sphere
# axis) x 4 by symmetry; Modest App. D config. 47. Independent of the radius
# as long as it is below a.
# Exact: F(sphere -> square) = asin(1/5)/pi = 0.06409421684897493
# (the seed paper prints 6.4084e-2, a transcription slip).
surfaces:
  - name: sphere
    type: sphere
    center: [0, 0, 6]
    radius: 1
    patches: [1, 1]
  - name: square            # z = 0, front = u x v = +z, towards the sphere
    type: rectangle
    origin: [-3, -3, 0]
    u: [6, 0, 0]
    v: [0, 6, 0]
    patches: [1, 1]
