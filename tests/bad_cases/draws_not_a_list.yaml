# Bad input: draws given as one mapping.
draws:
  mesh: {sphere: {}}
