# Bad input: a scale factor past the float range.
draws:
  - transform: [{scale: [1, 1, 1e39]}]
    mesh: {sphere: {}}
