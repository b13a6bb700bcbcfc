# Seed case: a sphere of radius 1 at the centre of a closed cube of side 12
# ([-6, 6]^3) whose six faces face inwards (front = u x v points into the cube).
# Exact, by symmetry: F(sphere -> each face) = 1/6 = 0.16666666666666666,
# sum_j F(sphere -> j) = 1. The seed paper reached 6.44 % error with one
# patch per surface and 3.04 % with 32 patches.
surfaces:
  - name: sphere
    type: sphere
    center: [0, 0, 0]
    radius: 1
    patches: [1, 1]
  - name: z0                # z = -6, u x v = x x y = +z
    type: rectangle
    origin: [-6, -6, -6]
    u: [12, 0, 0]
    v: [0, 12, 0]
  - name: z1                # z = +6, u x v = y x x = -z
    type: rectangle
    origin: [-6, -6, 6]
    u: [0, 12, 0]
    v: [12, 0, 0]
  - name: x0                # x = -6, u x v = y x z = +x
    type: rectangle
    origin: [-6, -6, -6]
    u: [0, 12, 0]
    v: [0, 0, 12]
  - name: x1                # x = +6, u x v = z x y = -x
    type: rectangle
    origin: [6, -6, -6]
    u: [0, 0, 12]
    v: [0, 12, 0]
  - name: y0                # y = -6, u x v = z x x = +y
    type: rectangle
    origin: [-6, -6, -6]
    u: [0, 0, 12]
    v: [12, 0, 0]
  - name: y1                # y = +6, u x v = x x z = -y
    type: rectangle
    origin: [-6, 6, -6]
    u: [12, 0, 0]
    v: [0, 0, 12]
