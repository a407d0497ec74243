# Bad input: a misspelt backend in expect.
draws:
  - mesh: {sphere: {}}
expect:
  compare:
    - {expected: reference, actual: osmesa-softpip}
