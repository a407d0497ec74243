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
expect:
  probes:
    - region: [11, 18, 21, 28]
      rgba: [0, 0, 255, 255]
      why: "triangle 0 (v0 v1 v2) takes v2: blue"
    - region: [43, 18, 53, 28]
      rgba: [255, 0, 255, 255]
      why: "triangle 1 (v3 v4 v5) takes v5: magenta"
    - region: [30, 6, 33, 40]
      rgba: [0, 0, 0, 0]
      why: "between the triangles (x in -0.1..0.1): clear"
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
