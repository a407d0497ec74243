# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): light_diffuse.
lights: [{index: 0, diffuse: [1e40, 1, 1, 1]}]
draws:
  - mesh: {sphere: {}}
