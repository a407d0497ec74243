# Bad input: light index as text.
lights: [{index: zero}]
draws:
  - mesh: {sphere: {}}
