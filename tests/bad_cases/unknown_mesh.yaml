# Bad input: a mesh the format does not have.
draws:
  - mesh: {cone: {radius: 1}}
