# Proves the global ambient a_cs multiplies the material ambient a_cm (spec 2.14.1): a_cs =
# (1, 0.6, 0.2), default a_cm = 0.2, no light: (0.2, 0.12, 0.04) = (51, 31, 10) everywhere.
description: A coloured global ambient scaled by the default material ambient (51, 31, 10).
size: [64, 64]
light_model:
  ambient: [1, 0.6, 0.2, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [51, 31, 10, 255]
      why: >-
        no light: a_cm*a_cs = 0.2*(1, 0.6, 0.2) = (0.2, 0.12, 0.04) -> (51, 30.6 -> 31, 10.2 -> 10)
