# Bad input: size with only a width.
size: [128]
draws:
  - mesh: {sphere: {}}
