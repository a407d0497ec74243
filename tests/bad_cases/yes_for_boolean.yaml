# Bad input: 'yes', a boolean only in YAML 1.1.
light_model:
  two_side: yes
draws:
  - mesh: {sphere: {}}
