# Bad input: a rotation axis of two numbers.
draws:
  - transform: [{rotate: {angle: 30, axis: [0, 1]}}]
    mesh: {sphere: {}}
