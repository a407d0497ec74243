# Proves window z follows clip z, not eye distance (spec 2.11.1: z_w = (z_d + 1) / 2): with the
# default identity projection, z = -0.5 (the green quad) is nearer than z = 0.5 (red), the
# opposite of glOrtho's sense, so with the depth test green wins the overlap. Compare depth/test_on.
description: With an identity projection the quad at z = -0.5 is in front of the one at z = 0.5.
size: [64, 64]
enable: [depth_test]
draws:
  - mesh: {grid: {n: 1, size: 1.2}}
    transform:
      - translate: [-0.3, 0, 0.5]
    color: [1, 0, 0, 1]
  - mesh: {grid: {n: 1, size: 1.2}}
    transform:
      - translate: [0.3, 0, -0.5]
    color: [0, 1, 0, 1]
expect:
  probes:
    - region: [0, 0, 63, 10]
      rgba: [0, 0, 0, 0]
      why: >-
        below both quads (window y < 12.8): clear
    - region: [4, 14, 21, 49]
      rgba: [255, 0, 0, 255]
      why: >-
        red alone (x -0.9..-0.3, window 3.2..22.4): its colour (1, 0, 0, 1)
    - region: [24, 14, 40, 49]
      rgba: [0, 255, 0, 255]
      why: >-
        overlap: identity projection, z_w = (z + 1)/2: green 0.25 < red 0.75, LESS keeps green
    - region: [43, 14, 59, 49]
      rgba: [0, 255, 0, 255]
      why: >-
        green alone (x 0.3..0.9, window 41.6..60.8): its colour (0, 1, 0, 1)
