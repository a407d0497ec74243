# Bad input: a flow list without its closing bracket.
size: [128, 128
draws:
  - mesh: {sphere: {}}
