# Proves COLOR_MATERIAL mode EMISSION (spec 2.14.3): c = (1, 0.6, 0.2) replaces e_cm and is added
# everywhere: at the rim 0.04 + c = (255, 163, 61), at the centre 0.24 + c = (255, 214, 112).
description: Colour material in emission mode adds the colour everywhere.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
material:
  diffuse: [0.2, 0.2, 0.2, 1]
enable: [lighting, depth_test, color_material]
color_material: {mode: emission}
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [63, 63, 64, 64]
      rgba: [255, 214, 112, 255]
      why: >-
        centre, n.VP = n_z = 0.9986..1: c + 0.04 + 0.2*n_z = (1.24, 0.84, 0.44) -> (255, 214, 112)
