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
expect:
  probes:
    - {region: [0, 0, 63, 15], rgba: [0, 0, 0, 0], why: "below both quads (y < 19.2): clear"}
    - region: [5, 21, 26, 42]
      rgba: [0, 0, 0, 0]
      why: >-
        the CCW red quad is front-facing, culled: the clear colour
    - region: [37, 21, 58, 42]
      rgba: [0, 255, 0, 255]
      why: >-
        the CW green quad is back-facing, kept: (0, 1, 0, 1)
