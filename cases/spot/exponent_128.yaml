# Proves spot exponent 128 concentrates the light on the axis: (PV . s)^128 (spec 2.14.1) is 0.78
# at the vertices next to the centre (1/16 away) and 0.02 at 0.25 from the centre, although
# the 50 degree cutoff is the same as in spot/exponent_0.
description: The same 50 degree spotlight with exponent 128 is a small bright spot.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_exponent: 128
    spot_cutoff: 50
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
