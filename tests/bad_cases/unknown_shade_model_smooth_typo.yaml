# Bad input: shade_model smoth.
shade_model: smoth
draws:
  - mesh: {sphere: {}}
