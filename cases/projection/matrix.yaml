# Proves an explicit projection matrix is taken column-major, as glLoadMatrix takes it (spec
# 2.11.2): these 16 numbers are glOrtho(-2, 2, -2, 2, -10, 10), so the picture equals
# projection/ortho's exactly.
description: An explicit column-major matrix equal to projection/ortho's glOrtho.
projection:
  matrix: [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1]
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0.3, 0.5, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {cube: {size: 2}}
    transform:
      - rotate: {angle: 20, axis: [1, 0, 0]}
      - rotate: {angle: 30, axis: [0, 1, 0]}
