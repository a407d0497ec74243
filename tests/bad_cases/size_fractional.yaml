# Bad input: a fractional framebuffer height.
size: [128, 100.5]
draws:
  - mesh: {sphere: {}}
