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
expect:
  probes:
    - {region: [0, 0, 63, 15], rgba: [0, 0, 0, 0], why: "below both quads (y < 19.2): clear"}
    - region: [5, 21, 26, 42]
      rgba: [255, 0, 0, 255]
      why: >-
        the CCW red quad is front-facing, kept: (1, 0, 0, 1)
    - region: [37, 21, 58, 42]
      rgba: [0, 0, 0, 0]
      why: >-
        the CW green quad is back-facing, culled: the clear colour
