# Bad input: a misspelt material key.
material:
  shinyness: 64
draws:
  - mesh: {sphere: {}}
