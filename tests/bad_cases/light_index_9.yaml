# Bad input: light index 9.
lights: [{index: 9}]
draws:
  - mesh: {sphere: {}}
