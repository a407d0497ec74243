# Bad input: a tab used for indentation, which YAML forbids.
material:
	shininess: 10
draws:
  - mesh: {sphere: {}}
