# Bad input: a material for an unknown face.
material: {side: {diffuse: [1, 1, 1, 1]}}
draws:
  - mesh: {sphere: {}}
