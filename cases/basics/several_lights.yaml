# Proves that the contributions of several lights add (the sum over i in spec 2.14.1): red from
# the left, green from above, blue from the right; where two lights reach, the colours mix.
description: Three coloured directional lights on one sphere add up channel by channel.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    diffuse: [1, 0, 0, 1]
    position: [-1, 0, 0.5, 0]
  - index: 1
    diffuse: [0, 1, 0, 1]
    position: [0, 1, 0.5, 0]
  - index: 2
    diffuse: [0, 0, 1, 1]
    position: [1, 0, 0.5, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - at: [30, 30]
      rgba: [164, 10, 10, 255]
      why: >-
        n = (-0.654, -0.654, 0.379): red n.L = 0.755, 0.04 + 0.8*0.755 = 0.644 -> 164; g, b unlit
        10
    - at: [97, 30]
      rgba: [10, 10, 164, 255]
      why: >-
        n = (0.654, -0.654, 0.379): blue n.L = 0.755 -> 0.644 -> 164; red, green n.L < 0 -> 10
    - at: [30, 97]
      rgba: [164, 164, 10, 255]
      why: >-
        n = (-0.654, 0.654, 0.379): red and green n.L = 0.755 each -> 164, 164; blue 10
    - at: [97, 97]
      rgba: [10, 164, 164, 255]
      why: >-
        n = (0.654, 0.654, 0.379): green and blue n.L = 0.755 each -> 164, 164; red 10
