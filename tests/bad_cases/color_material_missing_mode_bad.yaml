# Bad input: colour material mode given as a number.
color_material: {face: front, mode: 2}
draws:
  - mesh: {sphere: {}}
