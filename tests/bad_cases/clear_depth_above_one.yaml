# Bad input: a clear depth outside [0, 1].
clear_depth: 2
draws:
  - mesh: {sphere: {}}
