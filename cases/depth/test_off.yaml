# Proves that without the depth test the later fragment overwrites (spec 4.1.6): depth/test_on's
# scene without depth_test shows the green quad over the red one where they overlap.
description: Without the depth test the later green quad covers the nearer red one.
size: [64, 64]
projection:
  ortho: {left: -1, right: 1, bottom: -1, top: 1, near: -1, far: 1}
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
        overlap, no depth test: the later green fragment replaces the nearer red one
    - region: [43, 14, 59, 49]
      rgba: [0, 255, 0, 255]
      why: >-
        green alone (x 0.3..0.9, window 41.6..60.8): its colour (0, 1, 0, 1)
