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
expect:
  probes:
    - region: [8, 8, 119, 119]
      rgba: [255, 255, 255, 255]
      why: >-
        all vertices |x|, |y| <= 0.875: d <= 1.59, 0.04 + 2*0.8/d >= 1.05, clamped to 1 -> 255
    - at: [0, 0]
      rgb: [246, 246, 246]
      why: >-
        corner vertex d = sqrt(3): 0.04 + 2*0.8/sqrt(3) = 0.964 (245.8); the pixel centre is 1/16
        of the way to the clamped vertex (-0.875, -0.875): 0.966 -> 246
