# Proves flat shading of TRIANGLE_STRIP takes triangle i's colour from vertex i + 2, counting from
# 0 (spec 2.14.7, flatshading table): from left to right the four triangles are blue, yellow,
# cyan, magenta.
description: Flat TRIANGLE_STRIP, blue, yellow, cyan, magenta triangles (vertex i + 2).
size: [64, 64]
shade_model: flat
draws:
  - primitive: triangle_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.9, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [0, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, 0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0, 1, 1]}
