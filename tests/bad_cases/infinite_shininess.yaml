# Bad input: .inf as shininess.
material: {shininess: .inf}
draws:
  - mesh: {sphere: {}}
