# Proves spot exponent 128 at grazing angles (spec 2.14.1): a spotlight 0.25 above the quad, cutoff
# 90, so every vertex is inside the cone; (PV . s)^128 falls below 1e-38 (a single-precision
# denormal) beyond about 0.43 from the centre and must give 0, never NaN or garbage.
description: Spot exponent 128 from a low spotlight; the light vanishes smoothly to nothing.
lights:
  - index: 0
    position: [0, 0, 0.25, 1]
    spot_exponent: 128
    spot_cutoff: 90
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
