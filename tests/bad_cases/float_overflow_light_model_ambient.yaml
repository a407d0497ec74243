# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): light_model_ambient.
light_model: {ambient: [1e39, 0, 0, 1]}
draws:
  - mesh: {sphere: {}}
