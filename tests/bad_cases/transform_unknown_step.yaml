# Bad input: an unknown transform step.
draws:
  - transform: [{shear: [1, 0, 0]}]
    mesh: {sphere: {}}
