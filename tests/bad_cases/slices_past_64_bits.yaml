# Bad input: mesh slices past 64 bits.
draws:
  - mesh: {sphere: {slices: 99999999999999999999999}}
