# Bad input: a negative width.
size: [-16, 16]
draws:
  - mesh: {sphere: {}}
