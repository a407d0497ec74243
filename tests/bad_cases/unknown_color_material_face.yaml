# Bad input: an unknown colour-material face.
color_material: {face: both, mode: diffuse}
draws:
  - mesh: {sphere: {}}
