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
