# Bad input: a long octal size.
size: [0o7777777777777777777777777777, 16]
draws:
  - mesh: {sphere: {}}
