# Bad input: a mesh named as text.
draws:
  - mesh: sphere
