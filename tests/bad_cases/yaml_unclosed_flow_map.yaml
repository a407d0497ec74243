# Bad input: a flow mapping not closed.
material: {diffuse: [1, 1, 1, 1]
draws:
  - mesh: {sphere: {}}
