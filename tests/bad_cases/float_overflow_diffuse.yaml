# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): diffuse.
material: {diffuse: [1e308, 1, 1, 1]}
draws:
  - mesh: {sphere: {}}
