# Proves Lambert's term (n . VP) d_cm d_cli on a sphere over the 0.04 ambient floor: bright where
# the normal faces the light, falling to the ambient floor (10) at the terminator (spec 2.14.1).
description: A default-material sphere lit by a directional light from the upper right front.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - at: [93, 93]
      rgb: [214, 214, 214]
      why: >-
        X = Y = 0.576, n ~ L = (1,1,1)/sqrt(3): 0.04 + 0.8*1 = 0.84 -> 214 (213.7 Gouraud)
    - region: [51, 19, 57, 25]
      rgba: [10, 10, 10, 255]
      why: >-
        lower crescent, n.VP <= 0 at all vertices (n.L = -0.3 at (54, 22)): 0.04 -> 10
