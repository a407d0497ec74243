# Bad input: a framebuffer larger than 8192 x 8192.
size: [10000, 128]
draws:
  - mesh: {sphere: {}}
