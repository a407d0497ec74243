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
expect:
  probes:
    - {region: [9, 33, 15, 39], rgba: [0, 0, 255, 255], why: "triangle 0 (v0 v1 v2) takes v2: blue"}
    - region: [17, 18, 27, 28]
      rgba: [255, 255, 0, 255]
      why: "triangle 1 (v2 v1 v3) takes v3: yellow"
    - region: [38, 33, 44, 39]
      rgba: [0, 255, 255, 255]
      why: "triangle 2 (v2 v3 v4) takes v4: cyan"
    - region: [46, 18, 56, 28]
      rgba: [255, 0, 255, 255]
      why: "triangle 3 (v4 v3 v5) takes v5: magenta"
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
