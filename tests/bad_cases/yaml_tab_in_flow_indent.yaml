# Bad input: a tab before a block key on line 3.
material:
  diffuse: [1, 1, 1, 1]
	shininess: 5
draws:
  - mesh: {sphere: {}}
