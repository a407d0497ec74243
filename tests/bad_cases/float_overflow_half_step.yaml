# Bad input: 2^128 - 2^103, half a float step past the largest float, rounds to infinity.
material: {diffuse: [340282356779733661637539395458142568448, 1, 1, 1]}
draws:
  - mesh: {sphere: {}}
