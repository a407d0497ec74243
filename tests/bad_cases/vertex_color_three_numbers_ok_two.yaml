# Bad input: a vertex colour of two numbers.
draws:
  - vertices: [{position: [-1, -1, 0], color: [1, 0]}, {position: [1, -1, 0]}, {position: [0, 1, 0]}]
