# Bad input: a value past the float range (GL would get infinity, spec 2.1.1): clear.
clear: [0, 0, 1e39, 1]
draws:
  - mesh: {sphere: {}}
