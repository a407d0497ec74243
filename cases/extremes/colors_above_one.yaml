# Proves colours far above 1 are clamped per channel after lighting, per vertex (spec 2.14.6): a
# light of diffuse (4, 2, 1) and specular 3 on the default material. Red saturates wherever
# n . VP > 0.3, green where n . VP > 0.6, blue never from diffuse alone; the highlight is white.
# Clamping is per channel, so hues shift instead of the colour being scaled down.
description: A light of intensity (4, 2, 1) saturates each channel separately.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    diffuse: [4, 2, 1, 1]
    specular: [3, 3, 3, 1]
    position: [1, 0.9, 1.1, 0]
material:
  specular: [1, 1, 1, 1]
  shininess: 16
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
      why: "n.VP <= 0 at every vertex (so f = 0, no specular): a_cm*a_cs = 0.04 -> 10"
    - region: [68, 60, 79, 71]
      rgba: [255, 255, 255, 255]
      why: "every vertex > 1 in each channel, the least B at (0.138,-0.138,0.981): 0.04 +
        0.8*1*0.6288 + 3*(n.h = 0.8906)^16 = 1.013; clamped -> 255"
    - at: [44, 63]
      rgb: [255, 161, 87]
      why: "Gouraud 0.867 of (-0.383,0,0.924) n.VP 0.3646, 0.129 of (-0.375,-0.075,0.924) 0.3302,
        0.005 of (-0.191,-0.038,0.981) 0.4910, + 3*(n.h)^16 = 0.0134, 0.0087, 0.1123: R > 1 at all
        three; G 0.04 + 1.6*n.VP + spec = 0.630, B 0.04 + 0.8*n.VP + spec = 0.342 -> (255, 161,
        87)"
