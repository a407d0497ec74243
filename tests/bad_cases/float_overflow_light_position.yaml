# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): light_position.
lights: [{index: 0, position: [0, 0, 1e39, 1]}]
draws:
  - mesh: {sphere: {}}
