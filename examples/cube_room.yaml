# A closed unit cube room ([0, 1]^3), every face facing inwards
# (front = u x v points into the cube), 4 x 4 patches per face.
# Exact surface view factors: opposite faces 0.19982489569838738,
# adjacent faces 0.20004377607540315 (Howell C-11, C-14); rows sum to 1.
# Emissivities and boundary conditions are for `vfsolve radiate`:
# a hot floor, a cold ceiling and reradiating (adiabatic) walls.
solver:
  tolerance: 1.0e-6
  enforce: closure
  enclosure: true
surfaces:
  - name: floor             # z = 0, u x v = x x y = +z
    type: rectangle
    origin: [0, 0, 0]
    u: [1, 0, 0]
    v: [0, 1, 0]
    patches: [4, 4]
    emissivity: 0.9
    temperature: 400
  - name: ceiling           # z = 1, u x v = y x x = -z
    type: rectangle
    origin: [0, 0, 1]
    u: [0, 1, 0]
    v: [1, 0, 0]
    patches: [4, 4]
    emissivity: 0.9
    temperature: 300
  - name: wall_x0           # x = 0, u x v = y x z = +x
    type: rectangle
    origin: [0, 0, 0]
    u: [0, 1, 0]
    v: [0, 0, 1]
    patches: [4, 4]
    emissivity: 0.8
    heat_flux: 0
  - name: wall_x1           # x = 1, u x v = z x y = -x
    type: rectangle
    origin: [1, 0, 0]
    u: [0, 0, 1]
    v: [0, 1, 0]
    patches: [4, 4]
    emissivity: 0.8
    heat_flux: 0
  - name: wall_y0           # y = 0, u x v = z x x = +y
    type: rectangle
    origin: [0, 0, 0]
    u: [0, 0, 1]
    v: [1, 0, 0]
    patches: [4, 4]
    emissivity: 0.8
    heat_flux: 0
  - name: wall_y1           # y = 1, u x v = x x z = -y
    type: rectangle
    origin: [0, 1, 0]
    u: [1, 0, 0]
    v: [0, 0, 1]
    patches: [4, 4]
    emissivity: 0.8
    heat_flux: 0
