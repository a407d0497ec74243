# Proves cull_face FRONT (spec 3.5.1): the red counter-clockwise quad is front-facing and
# discarded; the green clockwise quad remains.
description: Culling front faces removes the counter-clockwise red quad.
size: [64, 64]
enable: [cull_face]
cull_face: front
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.4, 0], color: [1, 0, 0, 1]}
      - {position: [-0.1, -0.4, 0]}
      - {position: [-0.1, 0.4, 0]}
      - {position: [-0.9, 0.4, 0]}
      - {position: [0.1, -0.4, 0], color: [0, 1, 0, 1]}
      - {position: [0.1, 0.4, 0]}
      - {position: [0.9, 0.4, 0]}
      - {position: [0.9, -0.4, 0]}
