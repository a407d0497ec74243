# Bad input: 1025 slices, past the mesh limit.
draws:
  - mesh: {sphere: {slices: 1025}}
