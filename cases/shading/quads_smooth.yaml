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
expect:
  probes:
    - at: [17, 32]
      rgba: [142, 130, 51, 255]
      why: "(-0.453, 0.016) in quad 0: red (x + 0.9)/0.8 = 0.5586 -> 142, green (y + 0.8)/1.6 =
        0.5098 -> 130, blue 0.2 -> 51"
    - at: [49, 40]
      rgba: [142, 170, 255, 255]
      why: "(0.547, 0.266) in quad 1: red (x - 0.1)/0.8 = 0.5586 -> 142, green (y + 0.8)/1.6 =
        0.6660 -> 170, blue 1 -> 255"
    - region: [30, 10, 33, 54]
      rgba: [0, 0, 0, 0]
      why: "between the quads (x in -0.1..0.1): clear"
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
