# Proves the default lighting equation on the simplest scene: light 0 (directional, from +z,
# diffuse 1) head-on onto a quad with the default material (spec 2.14.1, defaults table 6.10).
# n . VP = 1, so c = 0.2*0.2 (global ambient) + 0.8*1 = 0.84: expect round(0.84*255) = 214.
description: Default light 0 head-on onto a default-material quad gives grey 214 everywhere.
size: [64, 64]
lights:
  - index: 0
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 214, 214, 255]
      why: >-
        0.2*0.2 + 0.8*1*(n.VP = 1) = 0.84 -> 214 (214.2)
