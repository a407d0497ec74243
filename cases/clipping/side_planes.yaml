# Proves clipping against the side planes does not change interpolated colours (spec 2.14.8: the
# colours of new vertices are interpolated like their positions): a triangle ten times the
# viewport with red, green and blue corners far outside it. Every pixel shows the barycentric mix
# of the unclipped triangle.
description: A huge triangle clipped by the side planes keeps its colour gradient.
draws:
  - primitive: triangles
    vertices:
      - {position: [-8, -3, 0], color: [1, 0, 0, 1]}
      - {position: [8, -3, 0], color: [0, 1, 0, 1]}
      - {position: [0, 9, 0], color: [0, 0, 1, 1]}
expect:
  probes:
    - at: [8, 8]
      rgba: [119, 91, 45, 255]
      why: >-
        X = Y = -0.867: blue = (Y + 3)/12 = 0.178, green = (1 - blue + X/8)/2 = 0.357, red 0.465
    - at: [64, 64]
      rgba: [95, 96, 64, 255]
      why: >-
        X = Y = 0.0078: blue = (Y + 3)/12 = 0.2507, green = 0.3752, red = 0.3742
    - at: [120, 110]
      rgba: [74, 102, 79, 255]
      why: >-
        X = 0.883, Y = 0.727: blue = (Y + 3)/12 = 0.311, green = 0.400, red = 0.290
