# Bad input: two_side given as yes (YAML 1.2: text).
light_model: {two_side: yes}
draws:
  - mesh: {sphere: {}}
