# Bad input: a projection with no form given.
projection: {}
draws:
  - mesh: {sphere: {}}
