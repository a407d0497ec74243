# Proves COLOR_MATERIAL mode DIFFUSE (spec 2.14.3): c = (1, 0.6, 0.2) replaces d_cm only, so the
# ambient stays grey: 0.04 + c at the centre, (255, 163, 61); grey 10 at the rim.
description: Colour material in diffuse mode tints only the diffuse term.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
enable: [lighting, depth_test, color_material]
color_material: {mode: diffuse}
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [63, 63, 64, 64]
      rgba: [255, 163, 61, 255]
      why: >-
        centre, n.VP = n_z = 0.9986..1: 0.2*0.2 + c*n_z = (1.04, 0.64, 0.24) -> (255, 163, 61)
