# Bad input: a look_at eye past the float range.
view: {look_at: {eye: [0, 0, 1e39], center: [0, 0, 0], up: [0, 1, 0]}}
draws:
  - mesh: {sphere: {}}
