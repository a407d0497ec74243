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
