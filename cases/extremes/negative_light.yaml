# Proves negative light colours are legal and subtract (spec 2.14.1: colour parameters have no
# range restriction): light 1 with diffuse -1 from the left darkens the left of a sphere lit by
# light 0 from the front; beyond about 45 degrees left the sum is negative and the clamp (spec
# 2.14.6) makes it black. The right half, which light 1 does not reach, is unchanged.
description: A light with negative diffuse darkens the left of a sphere to black.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
  - index: 1
    diffuse: [-1, -1, -1, 1]
    position: [-1, 0, 0, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [15, 53, 21, 59]
      rgba: [0, 0, 0, 255]
      why: "every vertex 0.04 + 0.8*n_z - 0.8*(-n_x) < 0, e.g. (-0.906,-0.180,0.383): 0.04 + 0.306
        - 0.725 = -0.379; clamped to 0; alpha 1 -> 255 (the clear alpha is 0)"
    - at: [64, 64]
      rgb: [214, 214, 214]
      why: "light 1 adds 0 (n_x >= 0); Gouraud 0.929 of the pole n_z = 1, 0.071 of
        (0.138,0.138,0.981): 0.04 + 0.8*0.9986 = 0.8389 -> 214"
    - at: [100, 64]
      rgb: [153, 153, 153]
      why: "right half, light 1 adds 0: Gouraud 0.875 of (0.707,0,0.707), 0.071 of
        (0.694,0.138,0.707), 0.054 of (0.831,0,0.556): 0.04 + 0.8*(n_z = 0.6989) = 0.5991 -> 153"
