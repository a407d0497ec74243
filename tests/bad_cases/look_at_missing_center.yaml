# Bad input: look_at without center.
view: {look_at: {eye: [0, 0, 3], up: [0, 1, 0]}}
draws:
  - mesh: {sphere: {}}
