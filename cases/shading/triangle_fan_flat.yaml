# Proves flat shading of TRIANGLE_FAN takes triangle i's colour from vertex i + 2, counting from 0
# (spec 2.14.7, flatshading table), never from the shared centre vertex 0 (red): blue, yellow,
# cyan, right to left.
description: Flat TRIANGLE_FAN, blue, yellow, cyan triangles, none red (vertex i + 2).
size: [64, 64]
shade_model: flat
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [0, -0.9, 0], color: [1, 0, 0, 1]}
      - {position: [0.9, 0, 0], color: [0, 1, 0, 1]}
      - {position: [0.45, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [-0.45, 0.8, 0], color: [1, 1, 0, 1]}
      - {position: [-0.9, 0, 0], color: [0, 1, 1, 1]}
