# Proves RESCALE_NORMAL undoes a uniform modelview scale of 1e-6 (spec 2.11.3): normals come out
# of the normal matrix 1e6 long and f = 1e-6 brings them back to unit length.
description: A sphere scaled by 1e-6 with RESCALE_NORMAL looks like the unscaled sphere.
projection:
  ortho: {left: -1.25e-6, right: 1.25e-6, bottom: -1.25e-6, top: 1.25e-6,
          near: -2.0e-6, far: 2.0e-6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, rescale_normal]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e-6, 1.0e-6, 1.0e-6]
