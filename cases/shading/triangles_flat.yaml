# Proves flat shading of TRIANGLES takes each triangle's colour from its last vertex, 3i + 2
# counting from 0 (spec 2.14.7, flatshading table): the left triangle is blue (vertex 2), the
# right one magenta (vertex 5).
description: Flat TRIANGLES, blue on the left, magenta on the right (last vertex of each).
size: [64, 64]
shade_model: flat
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.9, -0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.1, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [-0.5, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0.1, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, -0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.5, 0.8, 0], color: [1, 0, 1, 1]}
