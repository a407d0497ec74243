# Bad input: a spot exponent above 128.
lights:
  - index: 0
    spot_exponent: 129
draws:
  - mesh: {sphere: {}}
