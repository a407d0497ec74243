# Bad input: a Latin-1 byte inside a key.
matérial: {}
draws:
  - mesh: {sphere: {}}
