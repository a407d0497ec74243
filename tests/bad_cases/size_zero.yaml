# Bad input: a framebuffer width of 0.
size: [0, 128]
draws:
  - mesh: {sphere: {}}
