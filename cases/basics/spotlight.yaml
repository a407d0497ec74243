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
