# Proves NORMALIZE undoes a modelview scale of 0.01 (spec 2.11.3): normals grow to length 100 and
# are normalized back, so the picture equals basics/ambient_diffuse's. Compare
# normalize/scale_0_01_off.
description: A sphere scaled by 0.01 with NORMALIZE looks like the unscaled sphere.
projection:
  ortho: {left: -0.0125, right: 0.0125, bottom: -0.0125, top: 0.0125, near: -0.02, far: 0.02}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [0.01, 0.01, 0.01]
