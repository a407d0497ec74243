# Bad input: an unknown view form.
view: {orbit: {}}
draws:
  - mesh: {sphere: {}}
