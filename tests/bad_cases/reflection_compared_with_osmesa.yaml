# Bad input: specular_model: reflection compared with Mesa, which cannot render it.
specular_model: reflection
draws:
  - mesh: {sphere: {}}
expect:
  compare:
    - {expected: reference, actual: osmesa}
