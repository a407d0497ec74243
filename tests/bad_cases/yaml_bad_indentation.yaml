# Bad input: a value indented as if it were a key of the previous one.
material:
  shininess: 10
   diffuse: [1, 0, 0, 1]
draws:
  - mesh: {sphere: {}}
