# Bad input: a 1024 x 1024 torus: 2,099,200 vertices.
draws:
  - mesh: {torus: {sides: 1024, rings: 1024}}
