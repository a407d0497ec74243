# Bad input: content after an explicit document end and a new start.
draws:
  - mesh: {sphere: {}}
...
---
draws:
  - mesh: {sphere: {}}
