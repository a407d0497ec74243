# Proves cutoff 180 is no spotlight at all (spec 2.14.1: spot_i = 1 when c_rli = 180), whatever
# the direction and exponent: the light points away from the grid (spot_direction +z, exponent
# 128), every vertex is straight behind it (P_pli V . s_dli near -1, where any cone test or power
# would give 0 or a NaN from (-1)^128 in a careless pow), and the grid is lit as by a plain point
# light.
description: Cutoff 180 ignores a spot direction pointing away and exponent 128.
lights:
  - index: 0
    position: [0, 0, 0.5, 1]
    spot_direction: [0, 0, 1]
    spot_exponent: 128
    spot_cutoff: 180
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
