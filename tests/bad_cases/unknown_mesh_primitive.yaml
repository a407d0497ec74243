# Bad input: a sphere as quads.
draws:
  - mesh: {sphere: {primitive: quads}}
