# Proves two-sided lighting (spec 2.14.1, 2.14.2): a back-facing polygon is lit with the back
# material and the negated normal. Left quad faces the viewer (front, red diffuse); the right
# quad is turned 180 degrees about y, so it shows its back: its normal (0, 0, -1) is negated to
# (0, 0, 1), facing the light. Expect left (214, 10, 10), right (10, 214, 10).
description: Two-sided lighting lights a back face with the distinct back material.
light_model:
  two_side: true
lights:
  - index: 0
material:
  front: {diffuse: [0.8, 0, 0, 1]}
  back: {diffuse: [0, 0.8, 0, 1]}
enable: [lighting, depth_test]
draws:
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [-0.5, 0, 0]
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [0.5, 0, 0]
      - rotate: {angle: 180, axis: [0, 1, 0]}
expect:
  probes:
    - region: [10, 42, 54, 86]
      rgba: [214, 10, 10, 255]
      why: "left quad, front face, n = (0,0,1): front diffuse (0.8,0,0): (0.04 + 0.8*1, 0.04,
        0.04) = (0.84, 0.04, 0.04) -> (214, 10, 10)"
    - region: [74, 42, 118, 86]
      rgba: [10, 214, 10, 255]
      why: "right quad shows its back: back diffuse (0, 0.8, 0), normal -(0,0,-1) = (0,0,1):
        (0.04, 0.84, 0.04) -> (10, 214, 10)"
    - {region: [60, 40, 67, 88], rgba: [0, 0, 0, 0], why: "between the quads (x -0.1..0.1): clear"}
    - {region: [0, 0, 127, 30], rgba: [0, 0, 0, 0], why: "below the quads (y < -0.4): clear"}
