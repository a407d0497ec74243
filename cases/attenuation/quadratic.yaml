# Proves quadratic attenuation att = 1 / (k2 d^2) (spec 2.14.1, k0 = 0, k2 = 1): at the centre
# d = 1, 214; at the corners att * n . VP = 1 / (3 sqrt(3)), 0.04 + 0.8 * 0.192 = 0.194 (49).
description: Quadratic attenuation 1 / d^2 of a light at height 1 over a quad.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    constant_attenuation: 0
    quadratic_attenuation: 1
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: >-
        centre d = 1, att = 1/(k2 d^2) = 1: 0.04 + 0.8 = 0.84 -> 214 (213.6 Gouraud, 214.2)
    - at: [0, 0]
      rgb: [50, 50, 50]
      why: >-
        corner vertex 0.04 + 0.8/3^1.5 = 0.194 (49.5); the pixel centre is 1/16 of the way to
        (-0.875, -0.875), 0.04 + 0.8/2.53^1.5 = 0.239: 0.197 -> 50 (50.1..50.2)
