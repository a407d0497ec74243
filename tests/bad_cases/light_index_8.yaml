# Bad input: GL_LIGHT8 does not exist in a GL with 8 lights.
enable: [lighting]
lights:
  - index: 0
  - index: 8
draws:
  - mesh: {sphere: {}}
