# Proves GL's specular term uses the half vector, (n . h)^s with h = VP + (0,0,1) normalized
# (spec 2.14.1), not the reflection vector (r . v)^s taught as the Phong model. Same scene as
# basics/specular_reflection, which uses the reflection form: GL's highlight is larger (n . h is
# the cosine of about half the angle r . v measures).
description: Specular highlight at shininess 32 with GL's half-vector model.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 0.9, 1.1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [38, 24, 44, 30]
      rgba: [10, 10, 10, 255]
      why: >-
        n.VP <= 0 at all vertices (n.L = -0.28 at (41, 27)): f = 0, only 0.2*0.2 = 0.04 -> 10
    - at: [62, 82]
      rgba: [80, 80, 196, 255]
      why: >-
        n = (-0.029, 0.361, 0.932): n.L = 0.760, n.h = 0.936, (n.h)^32 = 0.122: r = g = 0.04 +
        0.2*0.760 + 0.122 = 0.314 -> 80, b = 0.04 + 0.8*0.760 + 0.122 = 0.770 -> 196
