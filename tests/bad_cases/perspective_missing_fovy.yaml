# Bad input: gluPerspective without its field of view.
projection:
  perspective: {aspect: 1, near: 1, far: 100}
draws:
  - mesh: {sphere: {}}
