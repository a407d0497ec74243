# Proves constant attenuation alone divides the light evenly (spec 2.14.1: att = 1 / k0 for
# k1 = k2 = 0): k0 = 2 halves the positional light, 0.04 + 0.5 * 0.8 = 0.44 (112) at the centre,
# 0.04 + 0.5 * 0.8 / sqrt(3) = 0.271 (69) at the corners.
description: Constant attenuation 2 halves a positional light everywhere.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    constant_attenuation: 2
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [112, 112, 112]
      why: >-
        centre d = 1, att = 1/k0 = 0.5: 0.04 + 0.5*0.8*1 = 0.44 -> 112 (112.2; 112.1 here)
    - at: [0, 0]
      rgb: [69, 69, 69]
      why: >-
        corner d = sqrt(3): 0.04 + 0.5*0.8/sqrt(3) = 0.271 -> 69 (69.1; 69.4 at the centre)
