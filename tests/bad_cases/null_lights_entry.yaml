# Bad input: a light entry that is null.
lights: [~]
draws:
  - mesh: {sphere: {}}
