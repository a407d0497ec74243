# Bad input: an alias to an anchor that does not exist.
material: *nowhere
draws:
  - mesh: {sphere: {}}
