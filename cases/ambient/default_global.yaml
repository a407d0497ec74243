# Proves the default global ambient (0.2, 0.2, 0.2, 1) reaches every lit vertex even with no
# light enabled (spec 2.14.1, table 6.9): 0.2 * 0.2 = 0.04 (10) everywhere.
description: Lighting on and no light enabled leaves the default global ambient (10).
size: [64, 64]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 10, 255]
      why: >-
        no light: e + a_cm*a_cs = 0 + 0.2*0.2 = 0.04 -> 10 (10.2); alpha = d_cm's 1
