# Bad input: a negative comparison threshold.
draws:
  - mesh: {sphere: {}}
expect:
  compare:
    - {actual: osmesa, threshold: -1}
