# Bad input: an unknown key in a vertex.
draws:
  - vertices: [{position: [-1, -1, 0], texcoord: [0, 0]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
