# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): specular.
material: {specular: [1, 1, 3.5e38, 1]}
draws:
  - mesh: {sphere: {}}
