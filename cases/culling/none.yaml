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
