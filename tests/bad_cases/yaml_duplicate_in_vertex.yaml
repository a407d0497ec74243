# Bad input: a duplicate key inside a vertex.
draws:
  - vertices: [{position: [0, 0, 0], position: [1, 1, 1]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
