# Proves light 7 works alone, with its own parameters (spec 2.14.1, GL_LIGHT7): only light
# 7 is enabled, with diffuse (0.75, 0.25, 0.5), head-on onto a default-material quad.
# Expect 0.04 + 0.8 * diffuse per channel: (163, 61, 112).
description: Light 7 alone, diffuse (0.75, 0.25, 0.5), lights a quad (163, 61, 112).
size: [64, 64]
lights:
  - index: 7
    diffuse: [0.75, 0.25, 0.5, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [163, 61, 112, 255]
      why: "light 7 from (0,0,1), n.VP = 1: 0.04 + 0.8*(0.75, 0.25, 0.5) = (0.64, 0.24, 0.44) ->
        (163, 61, 112)"
