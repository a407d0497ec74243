# Bad input: a torus of two sides.
draws:
  - mesh: {torus: {sides: 2}}
