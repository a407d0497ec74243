# Proves light 5 works alone, with its own parameters (spec 2.14.1, GL_LIGHT5): only light
# 5 is enabled, with diffuse (1, 0, 1), head-on onto a default-material quad.
# Expect 0.04 + 0.8 * diffuse per channel: (214, 10, 214).
description: Light 5 alone, diffuse (1, 0, 1), lights a quad (214, 10, 214).
size: [64, 64]
lights:
  - index: 5
    diffuse: [1, 0, 1, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 10, 214, 255]
      why: "light 5 from (0,0,1), n.VP = 1: 0.04 + 0.8*(1, 0, 1) -> (214, 10, 214)"
