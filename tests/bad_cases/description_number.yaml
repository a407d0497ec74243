# Bad input: a description that YAML reads as a number.
description: 42
draws:
  - mesh: {sphere: {}}
