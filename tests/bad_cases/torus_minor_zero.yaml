# Bad input: a torus with a zero tube radius.
draws:
  - mesh: {torus: {minor_radius: 0}}
