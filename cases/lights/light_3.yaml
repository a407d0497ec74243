# Proves light 3 works alone, with its own parameters (spec 2.14.1, GL_LIGHT3): only light
# 3 is enabled, with diffuse (0, 0, 1), head-on onto a default-material quad.
# Expect 0.04 + 0.8 * diffuse per channel: (10, 10, 214).
description: Light 3 alone, diffuse (0, 0, 1), lights a quad (10, 10, 214).
size: [64, 64]
lights:
  - index: 3
    diffuse: [0, 0, 1, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 214, 255]
      why: "light 3 from (0,0,1), n.VP = 1: 0.04 + 0.8*(0, 0, 1) -> (10, 10, 214)"
