# Bad input: a mesh with no shape.
draws:
  - mesh: {}
