# Proves attenuation scales the light's ambient term as well as diffuse and specular (spec 2.14.1:
# att multiplies the whole bracket): light ambient 1, diffuse 0, k0 = 2, so the light adds
# 0.2 * 1 / 2 = 0.1 to the global 0.04: 0.14 (36) everywhere.
description: Attenuation halves a light's ambient contribution too (36).
size: [64, 64]
lights:
  - index: 0
    ambient: [1, 1, 1, 1]
    diffuse: [0, 0, 0, 1]
    position: [0, 0, 1, 1]
    constant_attenuation: 2
enable: [lighting]
draws:
  - mesh: {grid: {n: 4, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [36, 36, 36, 255]
      why: >-
        att = 1/k0 = 1/2, d_cl = 0: 0.2*0.2 + 0.5*(0.2*1) = 0.14 -> 36 (35.7)
