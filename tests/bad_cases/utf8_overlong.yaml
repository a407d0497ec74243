# Bad input: an overlong UTF-8 encoding (0xC0 0xAF) in a description.
description: a¿Øb
draws:
  - mesh: {sphere: {}}
