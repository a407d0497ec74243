# Proves a triangle crossing the near plane is clipped in homogeneous space (spec 2.12) and its
# colours are interpolated to the new vertices (spec 2.14.8): the blue vertex is behind the eye
# (z = 0.5, clip w < 0). What remains is a trapezoid from the red and green vertices to the near
# plane, its top edge a quarter of the way to blue. Dividing by w before clipping would fold it
# over.
description: A triangle with a vertex behind the eye, clipped by the near plane to a trapezoid.
projection:
  perspective: {fovy: 60, aspect: 1, near: 1, far: 10}
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.5, -0.5, -1.5], color: [1, 0, 0, 1]}
      - {position: [0.5, -0.5, -1.5], color: [0, 1, 0, 1]}
      - {position: [0, 2, 0.5], color: [0, 0, 1, 1]}
