# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): emission.
material: {emission: [1, 1, 1, -1e300]}
draws:
  - mesh: {sphere: {}}
