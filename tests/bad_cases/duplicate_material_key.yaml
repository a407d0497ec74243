# Bad input: shininess given twice inside material.
material:
  shininess: 10
  diffuse: [1, 0, 0, 1]
  shininess: 20
draws:
  - mesh: {sphere: {}}
