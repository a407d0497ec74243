# Bad input: a spot cutoff between 90 and 180.
lights:
  - index: 0
    position: [0, 0, 2, 1]
    spot_cutoff: 120
draws:
  - mesh: {sphere: {}}
