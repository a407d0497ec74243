# Proves front_face CW reverses which winding is front (spec 3.5.1, FrontFace): culling back
# faces now discards the red counter-clockwise quad and keeps the green one.
description: With front_face CW, back-face culling removes the counter-clockwise red quad.
size: [64, 64]
enable: [cull_face]
front_face: cw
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
