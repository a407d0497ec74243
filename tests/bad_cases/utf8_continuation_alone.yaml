# Bad input: a lone continuation byte (0x80) on line 3.
description: ok
tags: [a]
# €
draws:
  - mesh: {sphere: {}}
