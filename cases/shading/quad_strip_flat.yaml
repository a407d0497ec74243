# Proves flat shading of QUAD_STRIP takes quad i's colour from vertex 2i + 3, counting from 0
# (spec 2.14.7, flatshading table): the left quad is (153, 51, 153) (vertex 3), the right one
# (255, 51, 51) (vertex 5).
description: Flat QUAD_STRIP, each quad has the colour of vertex 2i + 3.
size: [64, 64]
shade_model: flat
draws:
  - primitive: quad_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [0.2, 1, 1, 1]}
      - {position: [-0.9, -0.8, 0], color: [0.2, 0.2, 1, 1]}
      - {position: [0, 0.8, 0], color: [0.6, 1, 0.6, 1]}
      - {position: [0, -0.8, 0], color: [0.6, 0.2, 0.6, 1]}
      - {position: [0.9, 0.8, 0], color: [1, 1, 0.2, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0.2, 0.2, 1]}
