# Proves smooth shading of TRIANGLE_FAN interpolates from the shared first vertex (red, bottom)
# to each pair of rim vertices (spec 2.6.1, 2.14.7).
description: Smooth TRIANGLE_FAN, colours interpolated from the red centre to the rim.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [0, -0.9, 0], color: [1, 0, 0, 1]}
      - {position: [0.9, 0, 0], color: [0, 1, 0, 1]}
      - {position: [0.45, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [-0.45, 0.8, 0], color: [1, 1, 0, 1]}
      - {position: [-0.9, 0, 0], color: [0, 1, 1, 1]}
