# Proves RESCALE_NORMAL undoes a uniform modelview scale of 1e6 (spec 2.11.3): the normal matrix
# scales normals by 1e-6 and rescaling multiplies them by f = 1 / sqrt(m31^2 + m32^2 + m33^2) of
# the inverse, 1e6, so the picture equals extremes/modelview_scale_1e6's under NORMALIZE.
description: A sphere scaled by 1e6 with RESCALE_NORMAL looks like the unscaled sphere.
projection:
  ortho: {left: -1.25e+6, right: 1.25e+6, bottom: -1.25e+6, top: 1.25e+6,
          near: -2.0e+6, far: 2.0e+6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, rescale_normal]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e+6, 1.0e+6, 1.0e+6]
