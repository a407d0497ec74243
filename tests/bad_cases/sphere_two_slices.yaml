# Bad input: a sphere with 2 slices (it needs 3).
draws:
  - mesh: {sphere: {slices: 2}}
