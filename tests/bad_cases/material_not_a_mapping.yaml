# Bad input: a material given as a list.
material: [1, 1, 1, 1]
draws:
  - mesh: {sphere: {}}
