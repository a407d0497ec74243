# Proves NORMALIZE undoes a modelview scale of 10 (spec 2.11.3): the normal matrix (inverse
# transpose) shrinks normals to length 0.1; normalizing restores unit length, so the picture
# equals basics/ambient_diffuse's. Compare normalize/scale_10_off.
description: A sphere scaled by 10 with NORMALIZE looks like the unscaled sphere.
projection:
  ortho: {left: -12.5, right: 12.5, bottom: -12.5, top: 12.5, near: -20, far: 20}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [10, 10, 10]
