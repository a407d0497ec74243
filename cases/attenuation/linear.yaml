# Proves linear attenuation att = 1 / (k1 d) (spec 2.14.1, k0 = 0, k1 = 1): at the centre d = 1,
# att = 1, 214; at the corners d = sqrt(3), att * n . VP = 1/3, 0.04 + 0.8/3 = 0.307 (78).
description: Linear attenuation 1 / d of a light at height 1 over a quad.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    constant_attenuation: 0
    linear_attenuation: 1
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: >-
        centre d = 1, att = 1/(k1 d) = 1: 0.04 + 0.8 = 0.84 -> 214 (213.8 Gouraud, 214.2)
    - at: [0, 0]
      rgb: [79, 79, 79]
      why: >-
        corner vertex d = sqrt(3): 0.04 + 0.8/3 = 0.307 (78.2); the pixel centre is 1/16 of the way
        to (-0.875, -0.875), 0.04 + 0.8/2.53 = 0.356: 0.310 -> 79 (78.9..79.0)
