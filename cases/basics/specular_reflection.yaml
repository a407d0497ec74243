# Shows what the course's (r . v)^s Phong specular would draw for basics/specular_half_vector's
# scene: a smaller highlight at the same place. GL never computes this (spec 2.14.1 uses n . h),
# so only the reference renders it, in both precisions; no GL backend is compared.
description: The same highlight with the reflection-vector specular model, reference only.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 0.9, 1.1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
specular_model: reflection
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  compare:
    - {expected: reference, actual: reference-float}
    - {expected: reference-phong, actual: reference-phong-float}
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [38, 24, 44, 30]
      rgba: [10, 10, 10, 255]
      why: >-
        n.VP <= 0 at all vertices (n.L = -0.28 at (41, 27)): f = 0, only 0.2*0.2 = 0.04 -> 10
    - at: [62, 82]
      rgba: [49, 49, 165, 255]
      why: >-
        basics/specular_half_vector's pixel: r.v = 2(n.L)n_z - L_z = 0.784, 0.784^32 = 0.0004
        (n.h^32 gave 0.122): r = g = 0.04 + 0.2*0.760 = 0.192 -> 49, b = 0.04 + 0.8*0.760 = 0.648
        -> 165
