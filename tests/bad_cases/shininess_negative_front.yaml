# Bad input: a negative front shininess.
material: {front: {shininess: -0.5}}
draws:
  - mesh: {sphere: {}}
