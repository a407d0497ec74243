# Bad input: a negative constant attenuation.
lights:
  - index: 0
    position: [0, 0, 2, 1]
    constant_attenuation: -1
draws:
  - mesh: {sphere: {}}
