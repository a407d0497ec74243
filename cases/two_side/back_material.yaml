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
