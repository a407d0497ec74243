# Bad input: a light without its index.
lights:
  - diffuse: [1, 1, 1, 1]
draws:
  - mesh: {sphere: {}}
