# Bad input: lights given as one mapping.
lights: {index: 0}
draws:
  - mesh: {sphere: {}}
