# Bad input: a translation past the float range.
draws:
  - transform: [{translate: [1e39, 0, 0]}]
    mesh: {sphere: {}}
