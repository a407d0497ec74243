# Bad input: a vertex with a normal but no position.
draws:
  - vertices:
      - {normal: [0, 0, 1]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
