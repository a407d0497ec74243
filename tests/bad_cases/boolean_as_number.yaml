# Bad input: true where a number goes.
material: {shininess: true}
draws:
  - mesh: {sphere: {}}
