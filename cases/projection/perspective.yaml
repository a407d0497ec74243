# Proves the perspective projection of gluPerspective (spec 2.11.1, 2.11.2): a lit cube 5 units
# away at fovy 45; its far edges are shorter than its near ones. Compare projection/ortho.
description: A lit cube in perspective; parallel edges converge.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 10}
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
