# Proves the far plane clips (spec 2.12): a quad receding from z = -2 to z = -8 with far = 5 loses
# everything beyond z = -5; the cut is a straight horizontal edge and the colour there is the one
# interpolated at z = -5 (spec 2.14.8), half-way from red to blue.
description: A receding quad cut off by the far plane at z = -5.
projection:
  perspective: {fovy: 60, aspect: 1, near: 1, far: 5}
draws:
  - primitive: quads
    vertices:
      - {position: [-1, -1, -2], color: [1, 0, 0, 1]}
      - {position: [1, -1, -2]}
      - {position: [1, 1, -8], color: [0, 0, 1, 1]}
      - {position: [-1, 1, -8]}
expect:
  probes:
    - at: [64, 32]
      rgba: [225, 0, 30, 255]
      why: >-
        row centre y_ndc = -0.492 meets the quad at t = (2 y_ndc + f)/(2f - 6 y_ndc) = 0.1165 (f =
        cot 30), perspective-correct colour (1 - t, 0, t) = (225.3, 0, 29.7)
    - at: [64, 60]
      rgba: [146, 0, 109, 255]
      why: >-
        y_ndc = -0.0547: t = 0.4279, z = -4.57 (inside far = 5): (145.9, 0, 109.1)
    - region: [48, 65, 80, 76]
      rgba: [0, 0, 0, 0]
      why: >-
        beyond z = -5 (t > 0.5, window y > 64; unclipped the quad would reach y 77.9): clear
