# Bad input: a grid of zero cells.
draws:
  - mesh: {grid: {n: 0}}
