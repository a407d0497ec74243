# Proves smooth shading of QUADS (spec 3.5.1): red grows left to right, green bottom to top. The
# corner colours are an affine function of position, so every convex combination the spec allows
# for a polygon of more than three vertices (any triangulation) gives the same picture.
description: Smooth QUADS, affine corner colours interpolated, independent of triangulation.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.8, 0], color: [0, 0, 0.2, 1]}
      - {position: [-0.1, -0.8, 0], color: [1, 0, 0.2, 1]}
      - {position: [-0.1, 0.8, 0], color: [1, 1, 0.2, 1]}
      - {position: [-0.9, 0.8, 0], color: [0, 1, 0.2, 1]}
      - {position: [0.1, -0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0, 1, 1]}
      - {position: [0.9, 0.8, 0], color: [1, 1, 1, 1]}
      - {position: [0.1, 0.8, 0], color: [0, 1, 1, 1]}
