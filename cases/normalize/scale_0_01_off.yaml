# Proves that without NORMALIZE a modelview scale of 0.01 makes normals 100 long (spec 2.11.3),
# so n . VP reaches 100 and everything facing the light even slightly saturates: the terminator
# becomes a hard edge; the dark side stays at ambient (10).
description: A sphere scaled by 0.01 without NORMALIZE saturates wherever it faces the light.
projection:
  ortho: {left: -0.0125, right: 0.0125, bottom: -0.0125, top: 0.0125, near: -0.02, far: 0.02}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [0.01, 0.01, 0.01]
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [49, 16, 60, 27]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
