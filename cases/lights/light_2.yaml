# Proves light 2 works alone, with its own parameters (spec 2.14.1, GL_LIGHT2): only light
# 2 is enabled, with diffuse (0, 1, 0), head-on onto a default-material quad.
# Expect 0.04 + 0.8 * diffuse per channel: (10, 214, 10).
description: Light 2 alone, diffuse (0, 1, 0), lights a quad (10, 214, 10).
size: [64, 64]
lights:
  - index: 2
    diffuse: [0, 1, 0, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 214, 10, 255]
      why: "light 2 from (0,0,1), n.VP = 1: 0.04 + 0.8*(0, 1, 0) -> (10, 214, 10)"
