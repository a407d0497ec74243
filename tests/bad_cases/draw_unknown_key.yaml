# Bad input: an unknown key in a draw.
draws:
  - mesh: {sphere: {}}
    texture: brick
