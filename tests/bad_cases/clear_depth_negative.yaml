# Bad input: a negative clear depth.
clear_depth: -0.5
draws:
  - mesh: {sphere: {}}
