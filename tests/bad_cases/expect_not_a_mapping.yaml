# Bad input: expect given as a list.
expect: [reference]
draws:
  - mesh: {sphere: {}}
