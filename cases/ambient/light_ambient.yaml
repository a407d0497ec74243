# Proves a light's ambient term ignores the normal (spec 2.14.1: a_cm a_cli has no n . VP): a
# sphere lit from the right with light ambient 0.5; its dark side is 0.04 + 0.2 * 0.5 = 0.14 (36),
# not the 0.04 (10) of the global ambient alone.
description: A light's own ambient lifts the dark side of a sphere to 36.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    ambient: [0.5, 0.5, 0.5, 1]
    position: [1, 0, 0, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [24, 44, 56, 84]
      rgba: [36, 36, 36, 255]
      why: >-
        left half, n.VP = n_x <= 0 at every vertex: 0.2*0.2 + 0.2*0.5 = 0.14 -> 36 (35.7)
    - region: [89, 54, 89, 74]
      rgb: [137, 137, 137]
      why: >-
        X = 89.5/51.2 - 1.25 = 0.498; a vertex's n_x is its X and X is affine in window x, so
        Gouraud gives 0.14 + 0.8*0.498 = 0.538 -> 137 (137.3); per fragment 137.4..137.8
