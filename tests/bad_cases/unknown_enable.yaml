# Bad input: an unknown capability to enable.
enable: [lighting, fog]
draws:
  - mesh: {sphere: {}}
