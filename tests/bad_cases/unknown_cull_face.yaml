# Bad input: 'both' instead of front_and_back.
enable: [cull_face]
cull_face: both
draws:
  - mesh: {sphere: {}}
