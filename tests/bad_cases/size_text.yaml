# Bad input: a size written as text.
size: 64x64
draws:
  - mesh: {sphere: {}}
