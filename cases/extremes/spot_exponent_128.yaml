# Proves spot exponent 128 at grazing angles (spec 2.14.1): a spotlight 0.25 above the quad, cutoff
# 90, so every vertex is inside the cone; (PV . s)^128 is 0.02 one vertex (1/16) from the centre
# and falls below 1e-38 (a single-precision denormal) beyond about 0.43, where it must give 0,
# never NaN or garbage. Only the centre vertex is visibly lit.
description: Spot exponent 128 from a low spotlight lights only the vertex below it.
lights:
  - index: 0
    position: [0, 0, 0.25, 1]
    spot_exponent: 128
    spot_cutoff: 90
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
