# Bad input: a word where a number is expected.
material:
  shininess: high
draws:
  - mesh: {sphere: {}}
