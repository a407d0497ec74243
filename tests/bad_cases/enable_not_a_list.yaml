# Bad input: enable as one word, not a list.
enable: lighting
draws:
  - mesh: {sphere: {}}
