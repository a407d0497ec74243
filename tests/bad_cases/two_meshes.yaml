# Bad input: two meshes in one draw's mesh.
draws:
  - mesh: {sphere: {}, cube: {}}
