# Bad input: a negative quadratic attenuation.
lights:
  - index: 0
    position: [0, 0, 2, 1]
    quadratic_attenuation: -0.5
draws:
  - mesh: {sphere: {}}
