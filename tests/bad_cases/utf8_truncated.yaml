# Bad input: a multi-byte sequence cut short at the end of a tag.
tags: [caf√]
draws:
  - mesh: {sphere: {}}
