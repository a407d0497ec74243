# Bad input: a duplicate key inside a flow mapping.
lights: [{index: 0, diffuse: [1, 1, 1, 1], index: 1}]
draws:
  - mesh: {sphere: {}}
