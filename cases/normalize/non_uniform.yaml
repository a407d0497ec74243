# Proves normals follow the inverse transpose under non-uniform scale (spec 2.11.3): an ellipsoid
# (sphere scaled 1.8, 0.9, 1) with NORMALIZE. Its normals tilt towards y, so the shading follows the
# ellipsoid's true surface; transforming normals by the modelview itself would tilt them towards x.
description: An ellipsoid from a non-uniformly scaled sphere, lit with inverse-transpose normals.
projection:
  ortho: {left: -2, right: 2, bottom: -2, top: 2, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.8, 0.9, 1]
