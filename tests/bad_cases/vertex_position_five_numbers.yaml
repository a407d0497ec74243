# Bad input: a vertex position with five coordinates.
draws:
  - vertices:
      - {position: [0, 0, 0, 1, 0]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
