# Proves the orthographic projection of glOrtho (spec 2.11.2): the cube of projection/perspective
# with parallel edges staying parallel. projection/matrix gives the same matrix as 16 numbers.
description: The same lit cube in orthographic projection; parallel edges stay parallel.
projection:
  ortho: {left: -2, right: 2, bottom: -2, top: 2, near: -10, far: 10}
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0.3, 0.5, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {cube: {size: 2}}
    transform:
      - rotate: {angle: 20, axis: [1, 0, 0]}
      - rotate: {angle: 30, axis: [0, 1, 0]}
