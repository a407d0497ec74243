# Proves COLOR_MATERIAL mode AMBIENT_AND_DIFFUSE, the default (spec 2.14.3): c = (1, 0.6, 0.2)
# replaces a_cm and d_cm: at the centre 0.2 c + c = (255, 184, 61), at the rim 0.2 c = (51, 31, 10).
description: Colour material in the default mode replaces ambient and diffuse.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
enable: [lighting, depth_test, color_material]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [63, 63, 64, 64]
      rgba: [255, 184, 61, 255]
      why: >-
        centre, n.VP = n_z = 0.9986..1: 0.2c + c n_z = 1.2c = (1.2, 0.72, 0.24) -> (255, 184, 61);
        the pixel centres give 183.4 (Gouraud) .. 183.6, within 1
