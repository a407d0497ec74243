# Proves the spotlight factor (spec 2.14.1): a light at height 1 pointing straight down with
# cutoff 30 lights only vertices within 30 degrees of its axis, a disc of radius tan(30) = 0.577
# on the 2x2 quad; outside it only the global ambient remains (10). Per-vertex lighting makes the
# disc's rim follow the grid.
description: A downward spotlight with a 30 degree cutoff draws a lit disc on a quad.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_direction: [0, 0, -1]
    spot_cutoff: 30
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: >-
        below the light: spot = 1 (cutoff 30, exponent 0), n.VP = 1: 0.04 + 0.8 = 0.84 -> 214
    - region: [104, 0, 127, 127]
      rgba: [10, 10, 10, 255]
      why: >-
        x >= 0.625 at every vertex: more than 30 degrees off the axis, spot = 0: 0.04 -> 10
    - region: [0, 0, 23, 127]
      rgba: [10, 10, 10, 255]
      why: >-
        x <= -0.625 at every vertex: spot = 0, only the global ambient 0.04 -> 10
