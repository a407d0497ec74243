# Probes spot exponent 128 near the spot's axis (spec 2.14.1: spot_i = (P_pli V . s_dli)^128):
# the spotlight is 2 above a 16 x 16 grid of side 2, so a vertex k cells (0.125 k) from the axis
# has P_pli V . s_dli = 2 / sqrt(4 + (0.125 k)^2): 0.99805 at k = 1 (spot 0.779), 0.99228 at
# k = 2 (0.371), 0.98290 at k = 3 (0.110). The base is within 2e-3 of 1, where float's rounding
# of the cosine (6e-8) is multiplied by 128 in the power: the case measures that amplification.
description: Spot exponent 128 two units above a grid; the cone's core falls off in 3 cells.
lights:
  - index: 0
    position: [0, 0, 2, 1]
    spot_exponent: 128
    spot_cutoff: 45
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
