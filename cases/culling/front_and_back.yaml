# Proves cull_face FRONT_AND_BACK discards every polygon (spec 3.5.1): only the clear colour
# (black) remains.
description: Culling front and back faces leaves an empty, black image.
size: [64, 64]
enable: [cull_face]
cull_face: front_and_back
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
    - region: [0, 0, 63, 63]
      rgba: [0, 0, 0, 0]
      why: >-
        FRONT_AND_BACK culls both quads: the clear colour (0, 0, 0, 0) everywhere
