# Bad input: a 4-byte sequence past U+10FFFF (0xF4 0x90).
description: ô€€
draws:
  - mesh: {sphere: {}}
