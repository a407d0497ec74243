# Bad input: a vertex list with no vertices.
draws:
  - primitive: triangles
    vertices: []
