# Proves flat shading of QUADS takes each quad's colour from its last vertex, 4i + 3 counting from
# 0 (spec 2.14.7, flatshading table): left quad (0, 255, 51) and right quad (0, 255, 255), the
# top-left corners.
description: Flat QUADS, each quad has the colour of its fourth vertex.
size: [64, 64]
shade_model: flat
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
    - region: [6, 10, 25, 54]
      rgba: [0, 255, 51, 255]
      why: "quad 0 takes v3 (0, 1, 0.2): (0, 255, 51)"
    - region: [38, 10, 57, 54]
      rgba: [0, 255, 255, 255]
      why: "quad 1 takes v7 (0, 1, 1): (0, 255, 255)"
    - region: [30, 10, 33, 54]
      rgba: [0, 0, 0, 0]
      why: "between the quads (x in -0.1..0.1): clear"
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
