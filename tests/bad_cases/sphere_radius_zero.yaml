# Bad input: a sphere of radius 0.
draws:
  - mesh:
      sphere: {radius: 0}
