# Bad input: a vertex position as a mapping.
draws:
  - vertices: [{position: {x: 0}}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
