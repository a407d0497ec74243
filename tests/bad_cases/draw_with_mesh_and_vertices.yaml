# Bad input: a draw with both a mesh and a vertex list.
draws:
  - mesh: {cube: {}}
    vertices:
      - {position: [0, 0, 0]}
