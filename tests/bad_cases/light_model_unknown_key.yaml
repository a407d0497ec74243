# Bad input: an unknown light-model key.
light_model: {ambient: [0, 0, 0, 1], fog: true}
draws:
  - mesh: {sphere: {}}
