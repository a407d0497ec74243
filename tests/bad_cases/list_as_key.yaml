# Bad input: a list used as a key.
? [size]
: [64, 64]
draws:
  - mesh: {sphere: {}}
