# Bad input: 'triangle' for a vertex list's primitive.
draws:
  - primitive: triangle
    vertices:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
