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
expect:
  probes:
    - at: [32, 32]
      rgba: [142, 142, 138, 255]
      why: "(0.016, 0.016): red 0.55 + x/2 = 0.5578 -> 142, green 0.55 + y/2 = 0.5578 -> 142,
        blue 0.55 - x/2 = 0.5422 -> 138"
    - at: [20, 40]
      rgba: [94, 174, 186, 255]
      why: "(-0.359, 0.266): red 0.55 + x/2 = 0.3703 -> 94, green 0.55 + y/2 = 0.6828 -> 174,
        blue 0.55 - x/2 = 0.7297 -> 186"
    - {region: [0, 0, 5, 5], rgba: [0, 0, 0, 0], why: "left of the edge v1 v2: clear"}
    - {region: [0, 58, 5, 63], rgba: [0, 0, 0, 0], why: "left of the edge v0 v1: clear"}
