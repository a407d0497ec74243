# Bad input: a light index written as a 100-digit hexadecimal number.
lights: [{index: 0xFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFF}]
draws:
  - mesh: {sphere: {}}
