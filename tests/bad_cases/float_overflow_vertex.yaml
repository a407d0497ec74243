# Bad input: a vertex coordinate past the float range.
draws:
  - vertices: [{position: [-1, -1, 0]}, {position: [1e39, -1, 0]}, {position: [0, 1, 0]}]
