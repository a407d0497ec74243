# Proves that without NORMALIZE a modelview scale of 10 darkens diffuse lighting tenfold (spec
# 2.11.3: normals are transformed by the inverse transpose and used as they come): n . VP is at
# most 0.1, so the brightest point is 0.04 + 0.08 = 0.12 (31).
description: A sphere scaled by 10 without NORMALIZE is ten times too dark (31 at most).
projection:
  ortho: {left: -12.5, right: 12.5, bottom: -12.5, top: 12.5, near: -20, far: 20}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [10, 10, 10]
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [49, 16, 60, 27]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
