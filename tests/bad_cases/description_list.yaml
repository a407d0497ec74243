# Bad input: a description given as a list.
description: [a, b]
draws:
  - mesh: {sphere: {}}
