# Bad input: a single 1024 x 1024 sphere: 2,099,200 vertices, past the limit on its own.
draws:
  - mesh: {sphere: {slices: 1024, stacks: 1024}}
