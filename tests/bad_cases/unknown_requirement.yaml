# Bad input: a capability the catalog does not have (glsl-120 has a hyphen).
draws:
  - mesh: {sphere: {}}
expect:
  require: [glsl120]
