# Bad input: a misspelt shade model.
shade_model: smoth
draws:
  - mesh: {sphere: {}}
