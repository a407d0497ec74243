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
