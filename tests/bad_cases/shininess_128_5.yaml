# Bad input: shininess just past 128.
material: {shininess: 128.5}
draws:
  - mesh: {sphere: {}}
