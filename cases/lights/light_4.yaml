# Proves light 4 works alone, with its own parameters (spec 2.14.1, GL_LIGHT4): only light
# 4 is enabled, with diffuse (1, 1, 0), head-on onto a default-material quad.
# Expect 0.04 + 0.8 * diffuse per channel: (214, 214, 10).
description: Light 4 alone, diffuse (1, 1, 0), lights a quad (214, 214, 10).
size: [64, 64]
lights:
  - index: 4
    diffuse: [1, 1, 0, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 214, 10, 255]
      why: "light 4 from (0,0,1), n.VP = 1: 0.04 + 0.8*(1, 1, 0) -> (214, 214, 10)"
