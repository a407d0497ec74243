# Bad input: tags as a single word.
tags: spot
draws:
  - mesh: {sphere: {}}
