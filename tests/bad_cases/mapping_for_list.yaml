# Bad input: one light as a mapping, not a list of lights.
lights:
  index: 0
draws:
  - mesh: {sphere: {}}
