# Proves the spot factor applies to directional lights too (spec 2.14.1): P_pli V = (0, 0, -1) at
# every vertex, 45 degrees off the spot axis (1, 0, -1), outside the 30 degree cutoff, so spot = 0
# removes the light: only the global ambient remains, 10 everywhere. An implementation that
# evaluates the spot only for positional lights shows 214 instead.
description: A directional light whose direction is outside its own spot cone adds nothing (10).
size: [64, 64]
lights:
  - index: 0
    position: [0, 0, 1, 0]
    spot_direction: [1, 0, -1]
    spot_cutoff: 30
enable: [lighting]
draws:
  - mesh: {grid: {n: 4, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 10, 255]
      why: "PV.s = (0,0,-1).(1,0,-1)/sqrt2 = 0.707 < cos 30 = 0.866: spot = 0 at every vertex,
        0.2*0.2 = 0.04 -> 10 everywhere"
