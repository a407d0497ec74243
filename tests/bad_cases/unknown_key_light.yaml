# Bad input: 'light' instead of 'lights'.
light:
  - index: 0
draws:
  - mesh: {sphere: {}}
