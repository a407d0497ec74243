# Bad input: a 1024-slice sphere of 300 stacks as strips: 615,000 vertices make 614,400 triangles,
# past the triangle limit before the vertex limit.
draws:
  - mesh: {sphere: {slices: 1024, stacks: 300}}
