# Bad input: a light index that is not a whole number.
lights:
  - index: 1.5
draws:
  - mesh: {sphere: {}}
