# Proves a positional light in view space stays put in the world while the object moves (spec
# 2.14.1: the light's position is fixed at glLightfv time, before the draw's own transform): the
# light is at world (0, 0, 3), the sphere is translated to x = 1.5, so it is lit from its left.
description: A light fixed in the world lights a sphere moved to its right from the left.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 20}
view:
  look_at: {eye: [0, 0, 8], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0, 0, 3, 1]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - translate: [1.5, 0, 0]
