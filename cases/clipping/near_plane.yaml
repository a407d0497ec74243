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
expect:
  probes:
    - at: [63, 40]
      rgba: [118, 115, 22, 255]
      why: >-
        eye ray meets the triangle at (-0.006, -0.281, -1.325): barycentrics (0.462, 0.450, 0.088)
    - at: [50, 40]
      rgba: [157, 75, 22, 255]
      why: >-
        eye ray meets the triangle at (-0.161, -0.281, -1.325): barycentrics (0.617, 0.295, 0.088)
    - at: [64, 70]
      rgba: [98, 100, 57, 255]
      why: >-
        eye ray meets it at (0.005, 0.062, -1.051), near the cut z = -1: (0.383, 0.392, 0.225)
    - region: [40, 80, 88, 127]
      rgba: [0, 0, 0, 0]
      why: >-
        above the near-plane edge (window y 77.86, eye (+-0.375, 0.125, -1)): the clear colour
