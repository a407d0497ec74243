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
