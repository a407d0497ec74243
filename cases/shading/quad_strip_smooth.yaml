# Proves smooth shading of QUAD_STRIP (spec 2.6.1, 3.5.1) with colours affine in position (red
# and blue across, green up), so the result does not depend on how the quads are split.
description: Smooth QUAD_STRIP, affine colours interpolated over two quads.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: quad_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [0.2, 1, 1, 1]}
      - {position: [-0.9, -0.8, 0], color: [0.2, 0.2, 1, 1]}
      - {position: [0, 0.8, 0], color: [0.6, 1, 0.6, 1]}
      - {position: [0, -0.8, 0], color: [0.6, 0.2, 0.6, 1]}
      - {position: [0.9, 0.8, 0], color: [1, 1, 0.2, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0.2, 0.2, 1]}
