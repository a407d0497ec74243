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
