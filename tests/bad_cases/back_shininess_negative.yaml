# Bad input: a negative shininess for the back face only.
material:
  back:
    shininess: -1
draws:
  - mesh: {sphere: {}}
