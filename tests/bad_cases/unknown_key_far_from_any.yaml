# Bad input: a key nothing in the format resembles.
lights:
  - index: 0
    texture: brick.png
draws:
  - mesh: {sphere: {}}
