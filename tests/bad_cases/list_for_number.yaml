# Bad input: a list where one number is expected.
lights:
  - index: 0
    spot_exponent: [2]
draws:
  - mesh: {sphere: {}}
