# Bad input: an unknown key under expect.
expect: {tolerance: 3}
draws:
  - mesh: {sphere: {}}
