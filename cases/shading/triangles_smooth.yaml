# Proves smooth shading of TRIANGLES interpolates the three vertex colours over each triangle
# (spec 2.14.7, 3.5.1): red, green, blue corners on the left, yellow, cyan, magenta on the right.
description: Smooth TRIANGLES, vertex colours interpolated over two triangles.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.9, -0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.1, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [-0.5, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0.1, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, -0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.5, 0.8, 0], color: [1, 0, 1, 1]}
expect:
  probes:
    - at: [16, 23]
      rgba: [80, 90, 85, 255]
      why: "(-0.484, -0.266) in v0 v1 v2, weights (0.3135, 0.3525, 0.3340): red 0.3135 -> 80,
        green 0.3525 -> 90, blue 0.3340 -> 85"
    - at: [48, 23]
      rgba: [165, 170, 175, 255]
      why: "(0.516, -0.266) in v3 v4 v5 (yellow, cyan, magenta), weights (0.3135, 0.3525, 0.3340):
        red 0.6475 -> 165, green 0.6660 -> 170, blue 0.6865 -> 175"
    - region: [30, 6, 33, 40]
      rgba: [0, 0, 0, 0]
      why: "between the triangles (x in -0.1..0.1): clear"
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
