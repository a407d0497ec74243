# Proves the specular term f (n . h)^s_rm s_cm s_cli with shininess 8: the highlight sits where
# n is the half vector of the light and the (non-local) viewer (spec 2.14.1); the higher the
# exponent, the smaller the highlight. Compare basics/specular_1, _8, _32 and _128.
description: Blue sphere with a white highlight at shininess 8.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.5, 0.45, 1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 8
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [28, 31, 30, 33]
      rgba: [10, 10, 10, 255]
      why: >-
        n.VP <= 0 at all vertices (n.L = -0.17 at (29, 32)): f = 0, only 0.2*0.2 = 0.04 -> 10
    - region: [74, 68, 79, 73]
      rgba: [255, 255, 255, 255]
      why: >-
        the vertices round n = h = (0.217, 0.195, 0.956) have n.h >= 0.980, (n.h)^8 >= 0.85: r = g
        = 0.04 + 0.2 n.L + (n.h)^8 >= 1.08, clamped: white
