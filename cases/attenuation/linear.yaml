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
