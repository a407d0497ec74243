# Bad input: a normal with two components.
draws:
  - vertices:
      - {position: [0, 0, 0], normal: [0, 1]}
      - {position: [1, 0, 0]}
      - {position: [0, 1, 0]}
