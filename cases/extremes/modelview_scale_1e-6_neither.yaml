# Proves what a modelview scale of 1e-6 does without NORMALIZE or RESCALE_NORMAL (spec 2.11.3):
# the normals are 1e6 long, so n . VP is 1e6 times its unit value and the diffuse term saturates
# on the whole lit half; the terminator stays where n . VP changes sign, and the unlit half
# keeps the ambient 0.04 (10).
description: A sphere scaled by 1e-6 without NORMALIZE saturates wherever it faces the light.
projection:
  ortho: {left: -1.25e-6, right: 1.25e-6, bottom: -1.25e-6, top: 1.25e-6,
          near: -2.0e-6, far: 2.0e-6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e-6, 1.0e-6, 1.0e-6]
