# Bad input: size given twice; YAML parsers keep one silently.
size: [64, 64]
size: [128, 128]
draws:
  - mesh: {sphere: {}}
