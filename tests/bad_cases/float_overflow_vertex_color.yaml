# Bad input: a vertex colour past the float range.
draws:
  - vertices: [{position: [-1, -1, 0], color: [1e39, 0, 0, 1]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
