# Bad input: a colour key with no value.
material:
  diffuse:
  shininess: 10
draws:
  - mesh: {sphere: {}}
