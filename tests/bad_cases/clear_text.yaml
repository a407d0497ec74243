# Bad input: a clear colour as a word.
clear: black
draws:
  - mesh: {sphere: {}}
