# Bad input: a negative spot exponent.
lights: [{index: 0, spot_exponent: -1}]
draws:
  - mesh: {sphere: {}}
