# Proves shininess 0, the smallest legal value (spec 2.14.1, table 2.8: [0, 128]): (n . h)^0 = 1,
# so every vertex facing the light (f = 1, n . VP > 0) gets the full specular colour and the lit
# half of the sphere saturates to white, with a hard terminator; the far side stays at 10. The
# light's direction keeps every vertex off the terminator (|n . VP| > 0.003), where f would flip
# between 0 and 1 on rounding alone.
description: Shininess 0 turns the whole lit half of a sphere white.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 0.9, 1.1, 0]
material:
  specular: [1, 1, 1, 1]
  shininess: 0
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [36, 22, 46, 32]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: f = 0, no specular: a_cm*a_cs = 0.04 -> 10"
    - region: [56, 56, 72, 72]
      rgba: [255, 255, 255, 255]
      why: "n.VP > 0 at every vertex: f*(n.h)^0*s_cm*s_cl = 1 is added, >= 1.04 -> 255"
    - region: [72, 24, 91, 43]
      rgba: [255, 255, 255, 255]
      why: "n.VP > 0 at every vertex: 0.04 + 0.8*n.VP + 1 > 1 -> 255"
