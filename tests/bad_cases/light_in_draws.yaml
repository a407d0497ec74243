# Bad input: a light given in the draw list, where draws belong.
draws:
  - mesh: {sphere: {}}
  - index: 0
    diffuse: [1, 1, 1, 1]
