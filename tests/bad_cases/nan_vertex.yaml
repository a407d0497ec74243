# Bad input: .nan in a vertex.
draws:
  - vertices: [{position: [.nan, 0, 0]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
