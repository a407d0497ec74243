# Proves polygons of both windings are drawn when CULL_FACE is disabled (the default, spec
# 3.5.1): the red left quad is counter-clockwise in window space, the green right one clockwise;
# both show. The scene of every culling/ case.
description: Without culling both the CCW red quad and the CW green quad are drawn.
size: [64, 64]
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
        the CCW red quad (window x 3.2..28.8), not culled: its colour (1, 0, 0, 1)
    - region: [37, 21, 58, 42]
      rgba: [0, 255, 0, 255]
      why: >-
        the CW green quad (window x 35.2..60.8), not culled: its colour (0, 1, 0, 1)
