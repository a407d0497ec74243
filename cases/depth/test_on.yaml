# Proves the depth test keeps the nearer fragment whatever the drawing order (spec 4.1.6, LESS):
# the red quad (z = 0.5, nearer under glOrtho) is drawn first, the green one (z = -0.5) second;
# where they overlap (-0.3 < x < 0.3) red stays.
description: With the depth test the nearer red quad stays in front of the later green one.
size: [64, 64]
projection:
  ortho: {left: -1, right: 1, bottom: -1, top: 1, near: -1, far: 1}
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
      rgba: [255, 0, 0, 255]
      why: >-
        overlap: glOrtho z_w = (1 - z)/2: red 0.25 < green 0.75, LESS keeps the earlier red
    - region: [43, 14, 59, 49]
      rgba: [0, 255, 0, 255]
      why: >-
        green alone (x 0.3..0.9, window 41.6..60.8): its colour (0, 1, 0, 1)
