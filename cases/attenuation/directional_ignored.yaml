# Proves attenuation is ignored for directional lights (spec 2.14.1: att = 1 when P_pli has w = 0):
# heavy constant, linear and quadratic factors change nothing, 214 everywhere.
description: Attenuation factors on a directional light have no effect (214).
size: [64, 64]
lights:
  - index: 0
    constant_attenuation: 4
    linear_attenuation: 10
    quadratic_attenuation: 100
enable: [lighting]
draws:
  - mesh: {grid: {n: 4, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 214, 214, 255]
      why: >-
        w = 0: att = 1 whatever k0, k1, k2: 0.04 + 0.8*(n.VP = 1) = 0.84 -> 214 (214.2)
