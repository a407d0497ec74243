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
expect:
  probes:
    - region: [42, 26, 50, 34]
      rgba: [0, 0, 255, 255]
      why: "triangle 0 (v0 v1 v2) takes v2: blue"
    - region: [26, 34, 38, 46]
      rgba: [255, 255, 0, 255]
      why: "triangle 1 (v0 v2 v3) takes v3: yellow"
    - region: [13, 26, 21, 34]
      rgba: [0, 255, 255, 255]
      why: "triangle 2 (v0 v3 v4) takes v4: cyan"
    - region: [0, 58, 63, 63]
      rgba: [0, 0, 0, 0]
      why: "above the top edge y = 0.8 (window 57.6): clear"
    - region: [0, 0, 10, 10]
      rgba: [0, 0, 0, 0]
      why: "below the edge x + y = -0.9 (v0 v4): clear"
