# Proves smooth shading of TRIANGLE_STRIP interpolates across the four triangles the six vertices
# make (spec 2.6.1, 2.14.7), each triangle from its own three vertices.
description: Smooth TRIANGLE_STRIP, six vertex colours interpolated over four triangles.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangle_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.9, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [0, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, 0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0, 1, 1]}
