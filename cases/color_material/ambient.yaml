# Proves COLOR_MATERIAL mode AMBIENT (spec 2.14.3): the current colour c = (1, 0.6, 0.2) replaces
# a_cm only. Light ambient 0.8 and global 0.2 give c at the rim, (255, 153, 51); the grey diffuse
# 0.2 adds 0.2 at the centre: (255, 204, 102).
description: Colour material in ambient mode tints only the ambient term.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    ambient: [0.8, 0.8, 0.8, 1]
material:
  diffuse: [0.2, 0.2, 0.2, 1]
enable: [lighting, depth_test, color_material]
color_material: {mode: ambient}
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [63, 63, 64, 64]
      rgba: [255, 204, 102, 255]
      why: >-
        centre, n.VP = n_z = 0.9986..1: c*(0.2 + 0.8) + 0.2*n_z = (1.2, 0.8, 0.4) -> (255, 204,
        102)
