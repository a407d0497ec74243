# Proves a directional light can be a spotlight (spec 2.14.1): for P_pli with w = 0, the unit vector
# P_pli V is the light's direction negated, (0, 0, -1) here, the same at every vertex; it lies on
# the spot axis, so spot = 1 and the quad is 214 everywhere, as without the spot.
description: A directional light whose spot axis matches its direction lights the quad (214).
size: [64, 64]
lights:
  - index: 0
    position: [0, 0, 1, 0]
    spot_direction: [0, 0, -1]
    spot_cutoff: 30
enable: [lighting]
draws:
  - mesh: {grid: {n: 4, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 214, 214, 255]
      why: "PV = (0,0,-1) = s, 1 >= cos 30, spot = 1^0 = 1 at every vertex: 0.04 + 0.8*(n.VP = 1)
        = 0.84 -> 214 everywhere"
