# Bad input: a vertex-list primitive on a mesh draw.
draws:
  - mesh: {sphere: {}}
    primitive: triangles
