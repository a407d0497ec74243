# Bad input: a shininess above 128.
material:
  specular: [1, 1, 1, 1]
  shininess: 200
draws:
  - mesh: {sphere: {}}
