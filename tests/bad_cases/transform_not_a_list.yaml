# Bad input: a transform given as one mapping.
draws:
  - transform: {translate: [0, 0, -1]}
    mesh: {sphere: {}}
