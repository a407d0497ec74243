# Proves light 0 alone with its own defaults: diffuse and specular (1,1,1,1), directional from +z
# (spec table 6.10; lights 1..7 default to black). Head-on quad: expect 0.04 + 0.8 = 0.84 (214).
description: Light 0 with only its defaults lights a quad grey 214.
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
      why: "light 0 defaults: d_cl 1 from (0,0,1), n.VP = 1; s_cm = 0: 0.04 + 0.8*1 = 0.84 -> 214"
