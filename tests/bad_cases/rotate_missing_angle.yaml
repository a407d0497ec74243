# Bad input: a rotation without its angle.
draws:
  - mesh: {cube: {}}
    transform:
      - rotate: {axis: [0, 1, 0]}
