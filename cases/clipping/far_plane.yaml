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
