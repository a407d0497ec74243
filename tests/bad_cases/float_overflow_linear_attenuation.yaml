# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): linear_attenuation.
lights: [{index: 0, linear_attenuation: 1e39}]
draws:
  - mesh: {sphere: {}}
