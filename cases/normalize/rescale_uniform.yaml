# Proves RESCALE_NORMAL restores unit normals under a uniform scale (spec 2.11.3: the normal is
# multiplied by f = 1 / sqrt(m31^2 + m32^2 + m33^2) of the inverse modelview): scale 10 with
# RESCALE_NORMAL draws what normalize/scale_10 draws.
description: A sphere scaled by 10 with RESCALE_NORMAL looks like the unscaled sphere.
projection:
  ortho: {left: -12.5, right: 12.5, bottom: -12.5, top: 12.5, near: -20, far: 20}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, rescale_normal]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [10, 10, 10]
