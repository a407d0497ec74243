# Bad input: a comparison without the backend under test.
draws:
  - mesh: {sphere: {}}
expect:
  compare:
    - {expected: reference, threshold: 2}
