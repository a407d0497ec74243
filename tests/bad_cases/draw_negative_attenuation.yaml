# Bad input: a negative attenuation in a draw's override.
lights: [{index: 0}]
draws:
  - lights: [{index: 0, quadratic_attenuation: -2}]
    mesh: {sphere: {}}
