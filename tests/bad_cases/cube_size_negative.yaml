# Bad input: a cube of negative size.
draws:
  - mesh: {cube: {size: -2}}
