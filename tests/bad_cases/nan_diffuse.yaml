# Bad input: NaN in a colour.
material:
  diffuse: [0.8, .nan, 0.8, 1]
draws:
  - mesh: {sphere: {}}
