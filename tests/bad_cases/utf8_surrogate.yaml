# Bad input: a UTF-16 surrogate encoded as UTF-8 (0xED 0xA0 0x80).
description: xí €
draws:
  - mesh: {sphere: {}}
