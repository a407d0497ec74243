# Proves flat shading of POLYGON takes the colour of the first vertex, vertex 0 (spec 2.14.7,
# flatshading table), unlike every other primitive: the pentagon is (140, 255, 140).
description: Flat POLYGON, the pentagon has the colour of its first vertex.
size: [64, 64]
shade_model: flat
draws:
  - primitive: polygon
    vertices:
      - {position: [0, 0.9, 0], color: [0.55, 1, 0.55, 1]}
      - {position: [-0.9, 0.1, 0], color: [0.1, 0.6, 1, 1]}
      - {position: [-0.5, -0.9, 0], color: [0.3, 0.1, 0.8, 1]}
      - {position: [0.5, -0.9, 0], color: [0.8, 0.1, 0.3, 1]}
      - {position: [0.9, 0.1, 0], color: [1, 0.6, 0.1, 1]}
expect:
  probes:
    - region: [24, 24, 40, 40]
      rgba: [140, 255, 140, 255]
      why: "POLYGON takes v0 (0.55, 1, 0.55): 0.55*255 = 140.25 -> 140, 255, 140"
    - {region: [0, 0, 5, 5], rgba: [0, 0, 0, 0], why: "left of the edge v1 v2: clear"}
    - {region: [0, 58, 5, 63], rgba: [0, 0, 0, 0], why: "left of the edge v0 v1: clear"}
