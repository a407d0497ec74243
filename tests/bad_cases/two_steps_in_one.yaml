# Bad input: translate and scale in one transform step (order would be ambiguous).
draws:
  - mesh: {cube: {}}
    transform:
      - {translate: [1, 0, 0], scale: [2, 2, 2]}
