# Bad input: a hexadecimal integer past the float range.
material: {diffuse: [0x1FFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFF, 1, 1, 1]}
draws:
  - mesh: {sphere: {}}
