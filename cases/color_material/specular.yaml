# Proves COLOR_MATERIAL mode SPECULAR (spec 2.14.3): c = (1, 0.6, 0.2) replaces s_cm, so the
# highlight is orange on a grey sphere: at the centre 0.04 + 0.2 + c = (255, 214, 112), grey
# (0.04 + 0.2 n . VP) away from the highlight.
description: Colour material in specular mode colours only the highlight.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
material:
  diffuse: [0.2, 0.2, 0.2, 1]
  shininess: 16
enable: [lighting, depth_test, color_material]
color_material: {mode: specular}
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
