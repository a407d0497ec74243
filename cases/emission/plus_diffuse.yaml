# Proves emission adds the same amount everywhere, lit or not (spec 2.14.1): a sphere lit from the
# upper right with emission (0.3, 0, 0); its dark side is (0.34, 0.04, 0.04) = (87, 10, 10), not
# black, and the lit side is shifted to red.
description: A red emissive sphere under a white light glows red on its dark side.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 1, 1, 0]
material:
  emission: [0.3, 0, 0, 1]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [49, 16, 60, 27]
      rgba: [87, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: e + a_cm*a_cs = (0.3,0,0) + 0.04 = (0.34, 0.04, 0.04) ->
        (87, 10, 10)"
    - at: [64, 64]
      rgb: [207, 130, 130]
      why: "Gouraud 0.929 of the pole, n.VP = 0.5774, and 0.071 of (0.138,0.138,0.981), 0.7255:
        (0.3,0,0) + 0.04 + 0.8*0.5878 = (0.810, 0.510, 0.510) -> (207, 130, 130)"
