# Bad input: a colour material mode GL does not have.
color_material: {face: front, mode: shininess}
draws:
  - mesh: {sphere: {}}
