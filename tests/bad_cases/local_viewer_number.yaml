# Bad input: local_viewer given as 1.
light_model: {local_viewer: 1}
draws:
  - mesh: {sphere: {}}
