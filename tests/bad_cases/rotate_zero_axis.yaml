# Bad input: a rotation about the zero vector.
draws:
  - mesh: {cube: {}}
    transform:
      - rotate: {angle: 30, axis: [0, 0, 0]}
