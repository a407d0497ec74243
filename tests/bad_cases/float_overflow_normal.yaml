# Bad input: a normal past the float range.
draws:
  - vertices: [{position: [-1, -1, 0], normal: [0, 0, 1e39]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
