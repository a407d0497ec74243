# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): ambient.
material: {ambient: [1, 1e39, 1, 1]}
draws:
  - mesh: {sphere: {}}
