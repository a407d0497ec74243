# Bad input: a comparison written as a list, not a mapping.
expect:
  compare: [[reference, osmesa3]]
draws:
  - mesh: {sphere: {}}
