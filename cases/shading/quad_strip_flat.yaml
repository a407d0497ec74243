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
expect:
  probes:
    - region: [6, 10, 28, 54]
      rgba: [153, 51, 153, 255]
      why: "quad 0 (v0 v1 v3 v2) takes v3 (0.6, 0.2, 0.6): (153, 51, 153)"
    - region: [36, 10, 57, 54]
      rgba: [255, 51, 51, 255]
      why: "quad 1 (v2 v3 v5 v4) takes v5 (1, 0.2, 0.2): (255, 51, 51)"
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
