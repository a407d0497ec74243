# Bad input: 'lightning' in the enable list.
enable: [lightning, depth_test]
draws:
  - mesh: {sphere: {}}
