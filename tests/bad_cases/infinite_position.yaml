# Bad input: an infinite light position.
lights:
  - index: 0
    position: [0, 0, .inf, 1]
draws:
  - mesh: {sphere: {}}
