# Proves COLOR_MATERIAL with face BACK changes only the back material (spec 2.14.3): with
# two-sided lighting the front-facing left quad keeps the default grey (214), the back-facing
# right quad takes c = (1, 0.6, 0.2) as its diffuse: (255, 163, 61).
description: Colour material on the back face only; the front face keeps its own material.
light_model:
  two_side: true
lights:
  - index: 0
enable: [lighting, depth_test, color_material]
color_material: {face: back, mode: diffuse}
draws:
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [-0.5, 0, 0]
    color: [1, 0.6, 0.2, 1]
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [0.5, 0, 0]
      - rotate: {angle: 180, axis: [0, 1, 0]}
    color: [1, 0.6, 0.2, 1]
