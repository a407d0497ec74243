# Proves the ambient term alone has no shape: a_cm * a_cli does not depend on the normal, so a lit
# sphere is a flat disc (spec 2.14.1). Light ambient 1, global ambient 0, light diffuse 0:
# expect (153, 102, 51) on the whole disc.
description: Ambient-only lighting turns a sphere into a uniformly coloured disc.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
light_model:
  ambient: [0, 0, 0, 1]
lights:
  - index: 0
    ambient: [1, 1, 1, 1]
    diffuse: [0, 0, 0, 1]
material:
  ambient: [0.6, 0.4, 0.2, 1]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [30, 30, 97, 97]
      rgba: [153, 102, 51, 255]
      why: >-
        a_cm*a_cl = (0.6, 0.4, 0.2)*1, no normal: (153, 102, 51); alpha d_cm's 1
