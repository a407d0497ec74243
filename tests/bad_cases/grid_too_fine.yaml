# Bad input: a grid of 5000 x 5000 cells.
draws:
  - mesh: {grid: {n: 5000}}
