# Bad input: a torus as triangle strips.
draws:
  - mesh: {torus: {primitive: triangle_strip}}
