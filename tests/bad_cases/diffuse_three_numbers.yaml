# Bad input: an RGB colour where RGBA is expected.
material:
  diffuse: [1, 0, 0]
draws:
  - mesh: {sphere: {}}
