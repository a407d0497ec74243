# Bad input: a number with units.
material: {shininess: 10px}
draws:
  - mesh: {sphere: {}}
