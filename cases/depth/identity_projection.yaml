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
