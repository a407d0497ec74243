# Bad input: a grid of 2.5 cells.
draws:
  - mesh: {grid: {n: 2.5}}
