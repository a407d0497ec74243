# Proves attenuation has no cap (spec 2.14.1): k0 = 0.5 makes att = 2, so the light is twice its
# own colour; only the final clamp to [0, 1] (spec 2.14.6) limits it. The centre saturates
# (0.04 + 1.6 -> 255), the corners reach 0.04 + 2 * 0.8 / sqrt(3) = 0.964 (246).
description: Constant attenuation 0.5 doubles the light, which saturates in the middle.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    constant_attenuation: 0.5
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
