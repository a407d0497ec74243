# Bad input: a quoted number, which YAML reads as text.
material:
  shininess: "64"
draws:
  - mesh: {sphere: {}}
