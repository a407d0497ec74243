# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): spot_direction.
lights: [{index: 0, spot_direction: [0, 0, -1e39]}]
draws:
  - mesh: {sphere: {}}
