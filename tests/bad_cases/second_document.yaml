# Bad input: two YAML documents in one case file.
draws:
  - mesh: {sphere: {}}
---
draws:
  - mesh: {sphere: {}}
