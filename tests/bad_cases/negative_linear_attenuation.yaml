# Bad input: a negative linear attenuation.
lights: [{index: 0, linear_attenuation: -0.1}]
draws:
  - mesh: {sphere: {}}
