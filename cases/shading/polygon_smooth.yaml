# Proves smooth shading of POLYGON (spec 3.5.1) on a pentagon whose vertex colours are affine in
# position (r = 0.55 + x/2, g = 0.55 + y/2, b = 0.55 - x/2), so any triangulation agrees.
description: Smooth POLYGON, affine vertex colours interpolated over a pentagon.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: polygon
    vertices:
      - {position: [0, 0.9, 0], color: [0.55, 1, 0.55, 1]}
      - {position: [-0.9, 0.1, 0], color: [0.1, 0.6, 1, 1]}
      - {position: [-0.5, -0.9, 0], color: [0.3, 0.1, 0.8, 1]}
      - {position: [0.5, -0.9, 0], color: [0.8, 0.1, 0.3, 1]}
      - {position: [0.9, 0.1, 0], color: [1, 0.6, 0.1, 1]}
