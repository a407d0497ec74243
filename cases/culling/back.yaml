# Proves CULL_FACE with the default cull_face BACK and front_face CCW (spec 3.5.1): the green
# clockwise quad is back-facing and discarded; the red quad remains.
description: Culling back faces removes the clockwise green quad.
size: [64, 64]
enable: [cull_face]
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
