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
